#pragma once
// Image error of a render against a reference, through OpenImageIO's ImageBufAlgo::compare
// over the RGB channels (alpha, the coverage, is left out: it is not radiance).

#include "renderer/trace/tracer.h"

namespace reel {

struct ImageError {
    double rmse = 0;
    double psnr = 0;  // dB, over a peak of 1.0 (OIIO's convention); inf for identical images
    double max_error = 0;
    double mean_error = 0;
};

// Throws Error when the sizes differ.
ImageError compare_images(const Image& image, const Image& reference);

}  // namespace reel
