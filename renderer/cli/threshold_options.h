#pragma once
// The threshold flags `reel compare` and `reel golden` share, each filling one field of a
// ThresholdOverrides (renderer/compare/image_difference.h): a flag not given leaves the field
// to the command's defaults or to the golden manifest.

#include <CLI/CLI.hpp>

#include "renderer/compare/image_difference.h"

namespace reel {

inline void add_threshold_options(CLI::App* cmd, ThresholdOverrides& t) {
    const char* group = "Thresholds";
    cmd->add_option("--threshold", t.pixel_threshold,
                    "a pixel differs when any channel is off by more than this")
        ->check(CLI::NonNegativeNumber)
        ->group(group);
    cmd->add_option("--max-pixel-fraction", t.max_pixel_fraction,
                    "fail when more than this fraction (0..1) of the pixels differ")
        ->check(CLI::Range(0.0, 1.0))
        ->group(group);
    cmd->add_option("--max-abs", t.max_abs, "fail when any channel is off by more than this")
        ->check(CLI::NonNegativeNumber)
        ->group(group);
    cmd->add_option("--max-rmse", t.max_rmse, "fail when the RMSE over all channels is above this")
        ->check(CLI::NonNegativeNumber)
        ->group(group);
    cmd->add_option("--min-psnr", t.min_psnr, "fail when the PSNR (peak 1.0) is below this, in dB")
        ->group(group);
    cmd->add_option("--max-perceptual-fraction", t.max_perceptual_fraction,
                    "fail when more than this fraction (0..1) of the pixels differ visibly by "
                    "Yee's perceptual metric (OIIO compare_Yee; slower, measured only when given)")
        ->check(CLI::Range(0.0, 1.0))
        ->group(group);
    cmd->add_option("--max-nonfinite", t.max_nonfinite,
                    "fail when either image has more NaN/Inf samples than this")
        ->group(group);
}

}  // namespace reel
