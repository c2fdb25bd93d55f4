#pragma once
// How far apart two images are: the measures `reel compare` prints and the thresholds that turn
// them into pass or fail. OpenImageIO's ImageBufAlgo::compare does the pixel loop; reel adds the
// non-finite counts (computePixelStats) and the verdict. The golden tests, `reel compare` and
// `reel golden check` all judge images here, so the three can never disagree; `reel bench
// error` measures its images here too.

#include <OpenImageIO/imagebuf.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace reel {

// NaN and Inf samples of one image, over all channels.
struct NonFiniteCounts {
    std::size_t nan = 0;
    std::size_t inf = 0;
    std::size_t total() const { return nan + inf; }
};

struct ImageDifference {
    // Set when the images cannot be compared pixel by pixel (other size or channel count); the
    // measures below are then zero.
    std::string mismatch;
    int width = 0, height = 0, channels = 0;
    // Over every channel of every pixel, with non-finite samples replaced by 0 on both sides
    // first (they are counted apart), so that one NaN does not make the whole frame's RMSE NaN.
    double rmse = 0;
    double mean_abs = 0;
    double max_abs = 0;
    int max_x = 0, max_y = 0;  // where max_abs is
    // 20 log10(1 / rmse): the peak is 1.0, the white of a linear render; +inf when rmse is 0.
    double psnr = 0;
    // Pixels with any channel off by more than `pixel_threshold`.
    std::size_t pixels_over = 0;
    double pixel_threshold = 0;
    NonFiniteCounts nonfinite_a, nonfinite_b;
    // Pixels that Yee's perceptual metric (OIIO's compare_Yee: luminance 100 cd/m2, a 45 degree
    // field of view) finds visibly different; measured only when asked, as it is much slower.
    std::optional<std::size_t> perceptual_pixels;

    std::size_t pixels() const { return std::size_t(width) * std::size_t(height); }
    double fraction_over() const { return pixels() ? double(pixels_over) / double(pixels()) : 0; }
};

// When two images count as the same. Unset limits are not checked; `pixel_threshold` is what a
// pixel must differ by to count in pixels_over. The defaults are idiff's: any pixel off by more
// than 1e-6 fails, so that without options `reel compare` answers "are these the same".
struct CompareThresholds {
    double pixel_threshold = 1e-6;
    std::optional<double> max_pixel_fraction = 0.0;  // of the pixels over pixel_threshold
    std::optional<double> max_abs;                   // largest channel difference
    std::optional<double> max_rmse;
    std::optional<double> min_psnr;
    std::optional<double> max_perceptual_fraction;  // of the pixels Yee's metric finds different
    std::size_t max_nonfinite = 0;                  // NaN/Inf samples allowed in either image
};

// Limits given on a command line; each replaces only its own field.
struct ThresholdOverrides {
    std::optional<double> pixel_threshold, max_pixel_fraction, max_abs, max_rmse, min_psnr,
        max_perceptual_fraction;
    std::optional<std::size_t> max_nonfinite;
};
CompareThresholds with_overrides(CompareThresholds thresholds, const ThresholdOverrides& o);

// Both images as float; any channel count, but the two must agree. `perceptual` adds
// perceptual_pixels (RGB channels only).
ImageDifference measure_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                                   double pixel_threshold, bool perceptual = false);

// The same, measuring what `t` judges (its pixel threshold; Yee's metric when it has a limit).
ImageDifference measure_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                                   const CompareThresholds& t);

// What is over the limits, one phrase each ("rmse 0.021 > 0.01"); empty when the images pass.
std::vector<std::string> threshold_failures(const ImageDifference& d, const CompareThresholds& t);

// "12 of 6144 pixels (0.195%) over 0.01, max 0.031 at (3, 4), rmse 0.0021, psnr 53.6 dB"
std::string difference_summary(const ImageDifference& d);

// An image file as float (every channel), read now: an Error naming the file when it cannot be.
OIIO::ImageBuf read_float_image(const std::string& path);

}  // namespace reel
