#pragma once
// Closest-hit queries for a frame's primary rays on the device, without shading: the work of
// Embree's rtcIntersect1 (kernels/bench/cast.cl). `reel bench trace` times it against Embree
// on the same rays to compare traversal like for like, since the Whitted kernel's primary
// rate also pays for shading, the image and the ray counts; tests check its hits ray by ray.
// The rays are the Whitted kernel's, bit for bit (kernels/trace/camera_ray.h), and so are the
// pixel mapping and the traversal of the 8-wide layout, derived per call.

#include <vector>

#include "bvh/device_bvh.h"
#include "kernels/host/context.h"
#include "kernels/host/kernel_variants.h"
#include "renderer/trace/tracer.h"
#include "renderer/trace/wide_layout.h"

namespace reel {

struct PrimaryHits {
    // One entry per ray in the order of primary_rays() (renderer/bench/embree_anchor.h):
    // pixel rows top down, pixels left to right, then the pixel's samples row by row.
    std::vector<int> prims;  // triangle index, -1 on a miss
    std::vector<float> t;    // hit distance along the unit direction, +inf on a miss
    double cast_ms = 0;      // device time, layout_ms included (as the tracer's trace_ms)
    double layout_ms = 0;    // device time of the 8-wide layout (0 for an empty scene)
};

class PrimaryCaster {
  public:
    explicit PrimaryCaster(ClContext& cl);

    void set_pixel_mapping(PixelMapping m) { mapping_ = m; }

    // Casts the primary rays of `camera` at settings' size and spp through `bvh`, built over
    // `triangles` (bvh.triangles of them). Throws Error for invalid settings and
    // InternalError if a traversal stack overflowed.
    PrimaryHits cast(const cl::Buffer& triangles, const DeviceBvh& bvh, const Camera& camera,
                     const RenderSettings& settings);

  private:
    ClContext& cl_;
    PixelMapping mapping_;
    KernelVariants cast_;
    cl::Buffer placeholder_, overflow_, hits_;
    std::size_t hits_capacity_ = 0;
    WideLayout layout_;
};

}  // namespace reel
