#pragma once
// The image error of one builder's tree against a reference tree's over the same triangles,
// as `reel bench scale` measures it: the primary rays whose closest hit names another triangle,
// and the RMSE of two renders. Trees that differ only in how they break ties on shared edges
// give the same image; these measures show it. Here, without OpenImageIO, as reel_bench_core
// (and so reel-bench-gpu) links none: rgb_rmse() measures what renderer/bench/image_error.h's
// compare_images() measures as rmse, which its test checks.

#include <span>

#include "renderer/util/image.h"

namespace reel {

// The fraction of rays whose hit triangle (-1: a miss) differs from the reference's, 0 for no
// rays. Throws InternalError unless both cast the same rays (the same count).
double hit_mismatch(std::span<const int> prims, std::span<const int> reference);

// The RMSE over the RGB channels of every pixel (alpha, the coverage, left out), a non-finite
// sample counted as 0 on either side, as `reel compare` measures. Throws Error when the sizes
// differ; 0 for empty images.
double rgb_rmse(const Image& image, const Image& reference);

}  // namespace reel
