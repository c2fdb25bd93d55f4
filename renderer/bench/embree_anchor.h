#pragma once
// The CPU anchor of the trace benchmark: Embree's rtcIntersect1 on exactly the primary rays
// the trace kernel shoots (same camera model and sample grid, renderer/tracer.h), on a fixed
// number of std::threads. Available when reel is built with Embree (REEL_WITH_EMBREE).

#include <span>
#include <vector>

#include "kernels/shared/primitive.h"
#include "kernels/shared/trace_types.h"

namespace reel {

// The kernel's primary ray directions (kernels/trace/whitted.cl) for `params`, pixel by pixel
// in row order, samples_x * samples_y per pixel, as unnormalised float math of the kernel
// followed by a normalisation. Origins are the eye.
struct PrimaryRays {
    float eye[3] = {0, 0, 0};
    std::vector<float> dirs;  // 3 per ray
    std::size_t count() const { return dirs.size() / 3; }
};
PrimaryRays primary_rays(const TraceParams& params);

struct AnchorResult {
    double build_ms = 0;  // rtcCommitScene (BVH build, RTC_BUILD_QUALITY_HIGH)
    double trace_ms = 0;  // median wall time of the rtcIntersect1 pass over all rays
    long long rays = 0, hits = 0;
};

bool embree_anchor_available();

// Throws Error when Embree is not built in or fails.
AnchorResult embree_intersect_primary(std::span<const Triangle> triangles, const PrimaryRays& rays,
                                      int threads, int repeat);

}  // namespace reel
