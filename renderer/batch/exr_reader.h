#pragma once
// Frames read back: what `--resume` needs to make a finished frame's missing preview and
// stats.csv row again (frame_loop.h), and what renderer/preview makes previews from.

#include <map>
#include <string>

#include "renderer/util/image.h"

namespace reel {

// An EXR's RGBA as linear floats, rows from the top (alpha 1 when the file has none). Throws
// Error naming the file when it cannot be read or has fewer than 3 channels.
Image read_exr_image(const std::string& path);

// The string attributes of an EXR's header, by name (e.g. "reel:stats_row"). Throws Error
// naming the file when it cannot be read.
std::map<std::string, std::string> read_exr_text_attributes(const std::string& path);

}  // namespace reel
