#include "tests/golden/image_compare.h"

#include <vector>

#include "renderer/compare/difference_image.h"

namespace reel::golden {

CompareOutcome compare(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                       const CompareThresholds& thresholds, const std::string& diff_path) {
    const ImageDifference d = measure_difference(actual, expected, thresholds);
    const std::vector<std::string> failures = threshold_failures(d, thresholds);
    CompareOutcome out;
    out.same = failures.empty();
    out.summary = difference_summary(d);
    for (const std::string& f : failures) out.summary += "; " + f;
    if (!out.same && !diff_path.empty() && d.mismatch.empty()) {
        write_difference_image(actual, expected, diff_path, 0);
        out.summary += "; difference image: " + diff_path;
    }
    return out;
}

OIIO::ImageBuf to_image_buf(const Image& image) {
    const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgba.data());
    return buf;
}

}  // namespace reel::golden
