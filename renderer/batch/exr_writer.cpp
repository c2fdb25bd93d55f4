#include "renderer/batch/exr_writer.h"

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "kernels/host/error.h"
#include "renderer/batch/stale_temporaries.h"
#include "renderer/util/temporary_file.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

void check_destination(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent))
        throw Error(FileLoc{path}, "the output folder does not exist");
}

void check_image(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        throw InternalError("internal error: " + path + ": image of " +
                            std::to_string(image.width) + "x" + std::to_string(image.height) +
                            " has " + std::to_string(image.rgba.size()) +
                            " floats, not 4 per pixel");
}

// Opens `format`'s writer on `temp`, writes `pixels` of `type`, closes; throws on failure.
void write_file(const char* format, const std::string& temp, const std::string& path,
                const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* pixels) {
    auto out = OIIO::ImageOutput::create(format);
    if (!out)
        throw Error(FileLoc{path},
                    std::string("OpenImageIO has no ") + format + " writer: " + OIIO::geterror());
    if (!out->open(temp, spec) || !out->write_image(type, pixels) || !out->close())
        throw Error(FileLoc{path}, "cannot write: " + out->geterror());
}

}  // namespace

void write_exr(const std::string& path, const Image& image,
               const std::vector<ExrAttribute>& attributes, const ExrWriteOptions& options,
               const std::function<void()>& before_rename) {
    check_image(image, path);
    check_destination(path);
    if (!options.overwrite && fs::exists(path))
        throw Error(
            FileLoc{path},
            "the frame exists already (use --overwrite to replace it or --resume to skip it)");

    OIIO::ImageSpec spec(image.width, image.height, 4,
                         options.half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"R", "G", "B", "A"};
    spec.alpha_channel = 3;
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    for (const ExrAttribute& a : attributes) {
        std::visit([&](const auto& v) { spec.attribute(a.name, v); }, a.value);
    }
    TemporaryFile temp(path);
    const TemporaryLock lock(temp.path());  // until after the rename (stale_temporaries.h)
    write_file("openexr", temp.path(), path, spec, OIIO::TypeDesc::FLOAT, image.rgba.data());
    if (before_rename) before_rename();
    temp.commit();
}

float linear_to_srgb(float linear) {
    const float c = linear > 0.0f ? std::min(linear, 1.0f) : 0.0f;  // NaN -> 0
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

void write_png_preview(const std::string& path, const Image& image) {
    check_image(image, path);
    // RGB only: misses already carry the background colour, so the preview shows the frame as
    // rendered; with alpha, viewers would show the background as transparent.
    const std::size_t pixels = image.rgba.size() / 4;
    std::vector<std::uint8_t> rgb(pixels * 3);
    for (std::size_t p = 0; p < pixels; ++p)
        for (int c = 0; c < 3; ++c)
            rgb[3 * p + c] = static_cast<std::uint8_t>(
                std::lround(linear_to_srgb(image.rgba[4 * p + c]) * 255.0f));
    write_srgb_png(path, image.width, image.height, rgb);
}

void write_srgb_png(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgb) {
    if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
        throw InternalError("internal error: " + path + ": " + std::to_string(rgb.size()) +
                            " bytes for a " + std::to_string(width) + "x" + std::to_string(height) +
                            " RGB image");
    check_destination(path);
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    TemporaryFile temp(path);
    const TemporaryLock lock(temp.path());
    write_file("png", temp.path(), path, spec, OIIO::TypeDesc::UINT8, rgb.data());
    temp.commit();
}

Image as_stored_in_exr(const Image& image, bool half) {
    Image stored = image;
    if (half)
        for (float& v : stored.rgba) v = static_cast<float>(Imath::half(v));
    return stored;
}

std::string preview_path(const std::string& exr_path) {
    return std::filesystem::path(exr_path).replace_extension(".png").string();
}

}  // namespace reel
