#include "renderer/bench/image_error.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <limits>

#include "kernels/host/error.h"

namespace reel {
namespace {

OIIO::ImageBuf wrap(const Image& image) {
    const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgba.data());
    return buf;
}

}  // namespace

ImageError compare_images(const Image& image, const Image& reference) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("image compare: " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " against a " + std::to_string(reference.width) +
                    "x" + std::to_string(reference.height) + " reference");
    const OIIO::ImageBuf a = wrap(image), b = wrap(reference);
    OIIO::ROI rgb = a.roi();
    rgb.chbegin = 0;
    rgb.chend = 3;
    // compare() sets `error` when any value exceeds the fail threshold as well as on a real
    // failure; thresholds out of reach leave it meaning only the latter.
    const float never = std::numeric_limits<float>::max();
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(a, b, never, never, rgb);
    if (r.error) throw Error("image compare: OpenImageIO failed: " + OIIO::geterror());
    ImageError e;
    e.rmse = r.rms_error;
    e.psnr = r.rms_error > 0 ? r.PSNR : std::numeric_limits<double>::infinity();
    e.max_error = r.maxerror;
    e.mean_error = r.meanerror;
    return e;
}

}  // namespace reel
