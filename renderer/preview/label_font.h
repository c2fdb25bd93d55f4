#pragma once
// The font the contact sheet's frame numbers are drawn in. OpenImageIO's render_text() needs a
// TrueType file: on Debian 12 its default face is not installed ("Could not set default font
// face"), so reel names the file itself, from a list of the usual Debian fonts.

#include <string>
#include <vector>

namespace reel {

// The candidates in order: DejaVu Sans Bold and DejaVu Sans (Debian's fonts-dejavu-core, which
// .ci/install-deps installs), then Liberation Sans and FreeSans from other font packages.
const std::vector<std::string>& label_font_candidates();

// The first candidate that exists; throws Error naming the package to install and the files
// looked for when none does.
std::string find_label_font(const std::vector<std::string>& candidates = label_font_candidates());

}  // namespace reel
