#pragma once
// The golden tests' verdict on two images: reel's own comparison (renderer/compare/, the code
// behind `reel compare` and `reel golden check`) under a clip's thresholds, with a false-colour
// difference image written beside the rendered frame when the images differ.

#include <OpenImageIO/imagebuf.h>

#include <string>

#include "renderer/compare/image_difference.h"
#include "renderer/trace/tracer.h"

namespace reel::golden {

struct CompareOutcome {
    bool same = false;
    std::string summary;  // difference_summary(), then what is over the thresholds
};

// Compares `actual` with `expected`; when they differ and `diff_path` is not empty, writes the
// difference picture there (renderer/compare/difference_image.h, a PNG).
CompareOutcome compare(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                       const CompareThresholds& thresholds, const std::string& diff_path = "");

// A reel Image (linear RGBA floats) as an ImageBuf (a copy).
OIIO::ImageBuf to_image_buf(const Image& image);

}  // namespace reel::golden
