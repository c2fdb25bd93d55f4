#pragma once
// An independent CPU implementation of the Whitted model of kernels/trace/shading.h, in double
// precision, written from the same specification but sharing no code with the kernels (that is
// its purpose: an error in either shows up as a difference). Simple rather than fast: a plain
// median-split BVH, Moeller-Trumbore intersection, recursion for the ray tree, offsets of a
// fixed tiny fraction of the triangle's size for secondary rays. For tests and small scenes.

#include "renderer/trace/tracer.h"
#include "sequences/frame_scene.h"

namespace reel {

struct ReferenceStats {
    long long primary_rays = 0, shadow_rays = 0, secondary_rays = 0;
    long long total_internal_reflections = 0;  // dielectric hits with F = 1
};

// Same camera model, sampling grid, shading and output layout as Tracer::render.
Image render_reference(const FrameScene& scene, const Camera& camera,
                       const RenderSettings& settings, ReferenceStats* stats = nullptr);

}  // namespace reel
