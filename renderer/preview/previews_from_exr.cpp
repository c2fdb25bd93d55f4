#include "renderer/preview/previews_from_exr.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/exr_writer.h"

namespace reel {

Image read_exr_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(FileLoc{path}, "cannot read: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 3)
        throw Error(FileLoc{path}, "has " + std::to_string(spec.nchannels) +
                                       " channels; a preview needs R, G and B");
    Image image{spec.width, spec.height,
                std::vector<float>(static_cast<std::size_t>(spec.width) * spec.height * 4, 1.0f)};
    // Straight into the RGBA layout: 3 or 4 channels of each pixel, 4 floats apart.
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.rgba.data(),
                        4 * sizeof(float)))
        throw Error(FileLoc{path}, "cannot read: " + in->geterror());
    return image;
}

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
