#pragma once
// A rendered frame's pixels: what the tracer (renderer/trace) produces and the EXR writer,
// previews, comparisons and benches read. Here, not beside the Tracer, so that those need no
// OpenCL to handle an image.

#include <vector>

namespace reel {

// Linear RGBA, width * height * 4 floats, row 0 at the top.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

}  // namespace reel
