#include "renderer/preview/label_font.h"

#include <filesystem>

#include "kernels/host/error.h"

namespace reel {

const std::vector<std::string>& label_font_candidates() {
    static const std::vector<std::string> fonts = {
        "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf",
        "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
        "/usr/share/fonts/truetype/liberation2/LiberationSans-Bold.ttf",
        "/usr/share/fonts/truetype/liberation/LiberationSans-Bold.ttf",
        "/usr/share/fonts/truetype/freefont/FreeSansBold.ttf"};
    return fonts;
}

std::string find_label_font(const std::vector<std::string>& candidates) {
    std::string looked;
    for (const std::string& font : candidates) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(font, ec)) return font;
        looked += (looked.empty() ? "" : ", ") + font;
    }
    throw Error(
        "no font for the contact sheet's frame numbers: install the Debian package "
        "fonts-dejavu-core (looked for " +
        (looked.empty() ? std::string("no file") : looked) + ")");
}

}  // namespace reel
