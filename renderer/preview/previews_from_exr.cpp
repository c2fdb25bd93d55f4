#include "renderer/preview/previews_from_exr.h"

#include <algorithm>
#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/exr_reader.h"
#include "renderer/batch/exr_writer.h"

namespace reel {

std::vector<FrameFile> stale_previews(const std::vector<FrameFile>& frames) {
    std::vector<FrameFile> stale;
    for (const FrameFile& f : frames) {
        std::error_code png_missing, exr_missing;
        const auto png_time = std::filesystem::last_write_time(f.png, png_missing);
        const auto exr_time = std::filesystem::last_write_time(f.exr, exr_missing);
        // A missing EXR counts as stale too: making its preview then fails naming the EXR.
        if (png_missing || exr_missing || png_time < exr_time) stale.push_back(f);
    }
    return stale;
}

void make_preview(const FrameFile& frame) {
    write_png_preview(frame.png, read_exr_image(frame.exr));
}

}  // namespace reel
