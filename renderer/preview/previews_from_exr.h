#pragma once
// PNG previews made after the fact, for frames rendered without output.preview (or whose EXR
// was rendered again since): each EXR is read with OpenImageIO and encoded by the frame
// writer's own write_png_preview(), so a preview made here is the one the render would have
// written.

#include <string>
#include <vector>

#include "renderer/batch/exr_reader.h"  // read_exr_image
#include "renderer/preview/frame_files.h"
#include "renderer/util/image.h"

namespace reel {

// The frames whose preview must be made: the PNG is missing or older than the EXR.
std::vector<FrameFile> stale_previews(const std::vector<FrameFile>& frames);

// Makes (or replaces) `frame`'s preview from its EXR, which is only read.
void make_preview(const FrameFile& frame);

}  // namespace reel
