#include "renderer/compare/difference_image.h"

#include <OpenImageIO/imagebufalgo.h>

#include "kernels/host/error.h"
#include "renderer/util/temporary_file.h"

namespace reel {

double write_difference_image(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                              const std::string& path, double scale) {
    namespace iba = OIIO::ImageBufAlgo;
    const OIIO::ImageBuf diff = iba::fixNonFinite(iba::absdiff(a, b), iba::NONFINITE_BLACK);
    const OIIO::ImageBuf largest = iba::maxchan(diff);
    if (scale <= 0) {
        const iba::PixelStats stats = iba::computePixelStats(largest);
        scale = stats.max.empty() ? 0.0 : stats.max[0];
    }
    // All-equal images: any scale shows black; 1 keeps the division finite.
    const float gain = scale > 0 ? static_cast<float>(1.0 / scale) : 1.0f;
    const OIIO::ImageBuf picture =
        iba::color_map(iba::clamp(iba::mul(largest, gain), 0.0f, 1.0f), 0, "inferno");
    if (picture.has_error())
        throw Error(path + ": cannot draw the difference: " + picture.geterror());
    TemporaryFile temporary(path);  // removed unless renamed into place
    if (!picture.write(temporary.path(), OIIO::TypeDesc::UINT8, "png"))
        throw Error(path + ": cannot write the difference image: " + picture.geterror());
    temporary.commit();
    return scale;
}

}  // namespace reel
