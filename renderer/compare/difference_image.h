#pragma once
// The false-colour picture of where two images differ: per pixel the largest channel
// difference |a - b|, divided by a scale and shown through the "inferno" colour map (black: the
// same, yellow-white: at or above the scale). An 8-bit PNG, to be looked at, not measured.

#include <OpenImageIO/imagebuf.h>

#include <string>

namespace reel {

// Writes the picture of `a` against `b` (same size and channels) to `path`, through a temporary
// name. `scale` <= 0 uses the largest difference in the images, so the picture always shows
// where they differ; returns the scale used. NaN and Inf samples count as 0 here (reel compare
// reports them apart). Throws Error naming `path` when it cannot be written.
double write_difference_image(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                              const std::string& path, double scale);

}  // namespace reel
