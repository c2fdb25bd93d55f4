#pragma once
// Image error of a render against a reference over the RGB channels (alpha, the coverage, is
// left out: it is not radiance), measured as `reel compare` measures two images
// (compare/image_difference.h): rmse, mean and max over the channels, psnr 20 log10(1 / rmse).

#include "renderer/compare/image_difference.h"
#include "renderer/util/image.h"

namespace reel {

// Throws Error when the sizes differ.
ImageDifference compare_images(const Image& image, const Image& reference);

}  // namespace reel
