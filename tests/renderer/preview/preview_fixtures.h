#pragma once
// What the preview tests render from: a folder of tiny EXR frames as the frame loop writes them
// (reel:frame and reel:time_s attributes, frame_%04d.exr), each frame a colour of its own so
// that a thumbnail or a video frame shows which frame it is; and the pixels of a PNG the step
// writes.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/batch/exr_writer.h"
#include "renderer/preview/frame_files.h"
#include "tests/support/scratch_dir.h"

namespace reel::test {

// Frame f's linear colour: a distinct hue per frame, bright enough to survive sRGB and H.264.
inline Image frame_image(int frame, int width, int height) {
    Image image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 4)};
    const float r = 0.1f + 0.8f * static_cast<float>(frame % 3) / 2.0f;
    const float g = 0.1f + 0.8f * static_cast<float>(frame % 5) / 4.0f;
    const float b = 0.9f - 0.8f * static_cast<float>(frame % 7) / 6.0f;
    for (std::size_t p = 0; p < image.rgba.size() / 4; ++p) {
        image.rgba[4 * p + 0] = r;
        image.rgba[4 * p + 1] = g;
        image.rgba[4 * p + 2] = b;
        image.rgba[4 * p + 3] = 1.0f;
    }
    return image;
}

// frame_NNNN.exr for each of `frames` in `dir`, as rendered at `fps`; with `previews`, the PNG
// beside each as the frame loop writes it.
inline void write_frames(const std::string& dir, const std::vector<int>& frames, int width,
                         int height, double fps, bool previews) {
    for (const int f : frames) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.exr", f);
        const std::string exr = dir + "/" + name;
        const Image image = frame_image(f, width, height);
        write_exr(exr, image, {{"reel:frame", f}, {"reel:time_s", static_cast<float>(f / fps)}},
                  ExrWriteOptions{.half = false});
        if (previews) write_png_preview(preview_path(exr), image);
    }
}

struct Pixels {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    const std::uint8_t* at(int x, int y) const {
        return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    }
};

// An 8-bit image's first three channels; a failure and no pixels when it cannot be read.
inline Pixels read_pixels(const std::string& path) {
    Pixels px;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
        return px;
    }
    px.width = in->spec().width;
    px.height = in->spec().height;
    px.rgb.resize(static_cast<std::size_t>(px.width) * px.height * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.rgb.data()));
    return px;
}

}  // namespace reel::test
