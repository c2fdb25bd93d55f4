#pragma once
// Embree's rtcIntersect1 on the primary rays reel's kernels shoot, on a fixed number of
// std::threads: the cast of every Embree anchor (the trace bench's, embree_anchor.h; the
// scale bench's scene anchors, embree_scene.h and embree_dynamic_scene.h).

#include <vector>

#include "kernels/shared/trace_types.h"

// As embree3/rtcore_scene.h declares it, so that this header need not include Embree.
typedef struct RTCSceneTy* RTCScene;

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

// Wall milliseconds of one pass of rtcIntersect1 over all rays into the committed `scene`, on
// `threads` std::threads; *hits = the rays that hit. With `prims`, (*prims)[ray] = Embree's
// primID (the triangle index) or -1 on a miss; pass it only on untimed passes, its stores
// are not part of rtcIntersect1's work. Returns 0 without Embree.
double embree_cast(RTCScene scene, const PrimaryRays& rays, int threads, long long* hits,
                   std::vector<int>* prims = nullptr);

}  // namespace reel
