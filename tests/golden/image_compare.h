#pragma once
// Image comparison for the golden tests: OpenImageIO's ImageBufAlgo::compare over all four
// channels, judged against a golden::Tolerance, with an absolute-difference image written
// beside the rendered frame when the images differ.

#include <OpenImageIO/imagebuf.h>

#include <string>

#include "renderer/tracer.h"
#include "tests/golden/golden_clips.h"

namespace reel::golden {

struct CompareOutcome {
    bool same = false;
    std::string summary;  // "12 of 6144 pixels (0.2%) over 0.01, max error 0.031 at (3, 4)"
};

// Compares `actual` with `expected`; when they differ and `diff_path` is not empty, writes
// |actual - expected| there (float EXR, RGBA).
CompareOutcome compare(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& expected,
                       const Tolerance& tolerance, const std::string& diff_path = "");

// An EXR as a float RGBA ImageBuf, read now (an Error naming the file when it cannot be read).
OIIO::ImageBuf read_image(const std::string& path);

// A reel Image (linear RGBA floats) as an ImageBuf (a copy).
OIIO::ImageBuf to_image_buf(const Image& image);

}  // namespace reel::golden
