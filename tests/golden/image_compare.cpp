#include "tests/golden/image_compare.h"

#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>

#include "kernels/host/error.h"

namespace reel::golden {

CompareOutcome compare(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                       const Tolerance& tolerance, const std::string& diff_path) {
    CompareOutcome out;
    const OIIO::ImageSpec& a = actual.spec();
    const OIIO::ImageSpec& e = expected.spec();
    if (a.width != e.width || a.height != e.height || a.nchannels != e.nchannels) {
        out.summary = "size differs: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                      "x" + std::to_string(a.nchannels) + " vs " + std::to_string(e.width) + "x" +
                      std::to_string(e.height) + "x" + std::to_string(e.nchannels);
        return out;
    }
    // nfail counts pixels with any channel over failthresh (OIIO's per-pixel count).
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(
        actual, expected, tolerance.pixel_threshold, tolerance.pixel_threshold);
    const double pixels = double(a.width) * a.height;
    const double fraction = double(r.nfail) / pixels;
    out.same = !r.error && fraction <= tolerance.max_fraction && r.maxerror <= tolerance.max_error;
    char text[256];
    std::snprintf(text, sizeof text,
                  "%zu of %.0f pixels (%.3g%%) over %g (allowed %.3g%%), max error %.4g at (%d, "
                  "%d) (allowed %g), mean error %.3g",
                  r.nfail, pixels, 100.0 * fraction, tolerance.pixel_threshold,
                  100.0 * tolerance.max_fraction, r.maxerror, r.maxx, r.maxy, tolerance.max_error,
                  r.meanerror);
    out.summary = text;
    // OIIO also sets `error` when pixels fail; only an error without failing pixels is news.
    if (r.error && r.nfail == 0 && r.maxerror <= tolerance.max_error)
        out.summary += " (compare failed: " + actual.geterror() + ")";
    if (!out.same && !diff_path.empty()) {
        const OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, expected);
        if (diff.write(diff_path, OIIO::TypeDesc::FLOAT))
            out.summary += "; difference image: " + diff_path;
        else
            out.summary += "; could not write " + diff_path + ": " + diff.geterror();
    }
    return out;
}

OIIO::ImageBuf read_image(const std::string& path) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(path + ": cannot read image: " + buf.geterror());
    return buf;
}

OIIO::ImageBuf to_image_buf(const Image& image) {
    const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.rgba.data());
    return buf;
}

}  // namespace reel::golden
