#include "renderer/compare/image_difference.h"

#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "kernels/host/error.h"
#include "renderer/util/format.h"

namespace reel {
namespace {

NonFiniteCounts count_nonfinite(const OIIO::ImageBuf& image) {
    const OIIO::ImageBufAlgo::PixelStats stats = OIIO::ImageBufAlgo::computePixelStats(image);
    NonFiniteCounts counts;
    for (const auto n : stats.nancount) counts.nan += n;
    for (const auto n : stats.infcount) counts.inf += n;
    return counts;
}

// `image` with NaN and Inf samples set to 0, or `image` itself when it has none.
OIIO::ImageBuf finite_copy(const OIIO::ImageBuf& image, const NonFiniteCounts& counts) {
    if (counts.total() == 0) return image;
    return OIIO::ImageBufAlgo::fixNonFinite(image, OIIO::ImageBufAlgo::NONFINITE_BLACK);
}

}  // namespace

ImageDifference measure_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                                   double pixel_threshold, bool perceptual) {
    ImageDifference d;
    d.pixel_threshold = pixel_threshold;
    const OIIO::ImageSpec& sa = a.spec();
    const OIIO::ImageSpec& sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        d.mismatch = "size differs: " + std::to_string(sa.width) + "x" + std::to_string(sa.height) +
                     "x" + std::to_string(sa.nchannels) + " vs " + std::to_string(sb.width) + "x" +
                     std::to_string(sb.height) + "x" + std::to_string(sb.nchannels);
        return d;
    }
    d.width = sa.width;
    d.height = sa.height;
    d.channels = sa.nchannels;
    d.nonfinite_a = count_nonfinite(a);
    d.nonfinite_b = count_nonfinite(b);
    const float threshold = static_cast<float>(pixel_threshold);
    // nfail counts pixels with any channel over the fail threshold (OIIO's per-pixel count).
    const OIIO::ImageBuf finite_a = finite_copy(a, d.nonfinite_a);
    const OIIO::ImageBuf finite_b = finite_copy(b, d.nonfinite_b);
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(finite_a, finite_b, threshold, threshold);
    if (perceptual) {
        OIIO::ImageBufAlgo::CompareResults yee;
        const OIIO::ROI rgb(0, d.width, 0, d.height, 0, 1, 0, std::min(d.channels, 3));
        const int failed =
            OIIO::ImageBufAlgo::compare_Yee(finite_a, finite_b, yee, 100.0f, 45.0f, rgb);
        if (failed < 0) throw Error("perceptual comparison failed: " + finite_a.geterror());
        d.perceptual_pixels = static_cast<std::size_t>(failed);
    }
    d.rmse = r.rms_error;
    d.mean_abs = r.meanerror;
    d.max_abs = r.maxerror;
    d.max_x = r.maxx;
    d.max_y = r.maxy;
    d.pixels_over = r.nfail;
    d.psnr = d.rmse > 0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
    return d;
}

CompareThresholds with_overrides(CompareThresholds t, const ThresholdOverrides& o) {
    if (o.pixel_threshold) t.pixel_threshold = *o.pixel_threshold;
    if (o.max_pixel_fraction) t.max_pixel_fraction = o.max_pixel_fraction;
    if (o.max_abs) t.max_abs = o.max_abs;
    if (o.max_rmse) t.max_rmse = o.max_rmse;
    if (o.min_psnr) t.min_psnr = o.min_psnr;
    if (o.max_perceptual_fraction) t.max_perceptual_fraction = o.max_perceptual_fraction;
    if (o.max_nonfinite) t.max_nonfinite = *o.max_nonfinite;
    return t;
}

ImageDifference measure_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                                   const CompareThresholds& t) {
    return measure_difference(a, b, t.pixel_threshold, t.max_perceptual_fraction.has_value());
}

std::vector<std::string> threshold_failures(const ImageDifference& d, const CompareThresholds& t) {
    if (!d.mismatch.empty()) return {d.mismatch};
    std::vector<std::string> failures;
    for (const auto& [side, counts] : {std::pair{"A", d.nonfinite_a}, {"B", d.nonfinite_b}})
        if (counts.total() > t.max_nonfinite)
            failures.push_back(std::string(side) + " has " + std::to_string(counts.nan) +
                               " NaN and " + std::to_string(counts.inf) + " Inf samples (allowed " +
                               std::to_string(t.max_nonfinite) + ")");
    if (t.max_pixel_fraction && d.fraction_over() > *t.max_pixel_fraction)
        failures.push_back(format("%.4g%%", 100.0 * d.fraction_over()) + " of the pixels over " +
                           format("%g", d.pixel_threshold) + " > " +
                           format("%.4g%%", 100.0 * *t.max_pixel_fraction));
    if (t.max_abs && d.max_abs > *t.max_abs)
        failures.push_back("max difference " + format("%.4g", d.max_abs) + " > " +
                           format("%g", *t.max_abs));
    if (t.max_rmse && d.rmse > *t.max_rmse)
        failures.push_back("rmse " + format("%.4g", d.rmse) + " > " + format("%g", *t.max_rmse));
    if (t.max_perceptual_fraction && d.perceptual_pixels &&
        double(*d.perceptual_pixels) / double(d.pixels()) > *t.max_perceptual_fraction)
        failures.push_back(
            format("%.4g%%", 100.0 * double(*d.perceptual_pixels) / double(d.pixels())) +
            " of the pixels perceptibly different (Yee) > " +
            format("%.4g%%", 100.0 * *t.max_perceptual_fraction));
    if (t.min_psnr && d.psnr < *t.min_psnr)
        failures.push_back("psnr " + format("%.2f", d.psnr) + " dB < " + format("%g", *t.min_psnr) +
                           " dB");
    return failures;
}

std::string difference_summary(const ImageDifference& d) {
    if (!d.mismatch.empty()) return d.mismatch;
    char text[256];
    std::snprintf(text, sizeof text,
                  "%zu of %zu pixels (%.3g%%) over %g, max %.4g at (%d, %d), rmse %.3g, psnr "
                  "%.1f dB",
                  d.pixels_over, d.pixels(), 100.0 * d.fraction_over(), d.pixel_threshold,
                  d.max_abs, d.max_x, d.max_y, d.rmse, d.psnr);
    std::string s = text;
    if (d.perceptual_pixels)
        s += ", " + std::to_string(*d.perceptual_pixels) + " pixels perceptibly different (Yee)";
    for (const auto& [side, counts] : {std::pair{"A", d.nonfinite_a}, {"B", d.nonfinite_b}})
        if (counts.total())
            s += std::string(", ") + side + ": " + std::to_string(counts.nan) + " NaN " +
                 std::to_string(counts.inf) + " Inf";
    return s;
}

OIIO::ImageBuf read_float_image(const std::string& path) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(path + ": cannot read image: " + buf.geterror());
    return buf;
}

}  // namespace reel
