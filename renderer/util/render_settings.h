#pragma once
// How a frame is rendered (image size, samples, bounces, background, ambient): a job's
// `image:` and `render:` keys (renderer/job) as the tracer (renderer/trace) takes them. Here,
// not beside the Tracer, so that reading a job needs no OpenCL.

#include <glm/glm.hpp>

namespace reel {

struct RenderSettings {
    int width = 640, height = 360;
    int spp = 4;        // stratified samples per pixel (an n x m grid, see sample_grid())
    int max_depth = 6;  // bounces (mirror/refraction) after the primary hit
    glm::vec3 background{0.05f, 0.05f, 0.08f};
    float ambient = 0.03f;  // constant ambient term times albedo
};

}  // namespace reel
