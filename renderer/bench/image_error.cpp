#include "renderer/bench/image_error.h"

#include <OpenImageIO/imagebuf.h>

#include <limits>
#include <string>

#include "kernels/host/error.h"

namespace reel {
namespace {

// The image's RGB channels as a float buffer: every fourth value of its RGBA pixels left out.
OIIO::ImageBuf rgb_of(const Image& image) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgba.data(), 4 * sizeof(float));
    return buf;
}

}  // namespace

ImageDifference compare_images(const Image& image, const Image& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("image compare: " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " against a " + std::to_string(reference.width) +
                    "x" + std::to_string(reference.height) + " reference");
    // No pixel threshold: only the measures are wanted.
    return measure_difference(rgb_of(image), rgb_of(reference), std::numeric_limits<float>::max());
}

}  // namespace reel
