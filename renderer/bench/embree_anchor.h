#pragma once
// The CPU anchor of the trace benchmark: Embree's rtcIntersect1 on exactly the primary rays
// the trace kernel shoots (same camera model and sample grid, renderer/trace/tracer.h), on a fixed
// number of std::threads (embree_cast.h). Available when reel is built with Embree
// (REEL_WITH_EMBREE).

#include <memory>
#include <span>
#include <vector>

#include "kernels/shared/primitive.h"
#include "renderer/bench/embree_cast.h"

namespace reel {

bool embree_anchor_available();

// Embree's scene of the triangles (RTC_BUILD_QUALITY_HIGH), built once, and timed passes of
// rtcIntersect1 over a ray set on `threads` std::threads. One pass per call, so that the
// benchmark can interleave anchor passes with its own runs and compare neighbours in time:
// on a shared machine the load then weighs on both alike.
class EmbreeAnchor {
  public:
    // Throws Error when Embree is not built in or fails.
    EmbreeAnchor(std::span<const Triangle> triangles, int threads);
    ~EmbreeAnchor();
    EmbreeAnchor(const EmbreeAnchor&) = delete;
    EmbreeAnchor& operator=(const EmbreeAnchor&) = delete;

    double build_ms() const;  // rtcCommitScene wall time
    // Wall milliseconds of one pass over all rays; *hits = the rays that hit. With `prims`,
    // (*prims)[ray] = Embree's primID (the triangle index) or -1 on a miss; pass it only on
    // untimed passes, its stores are not part of rtcIntersect1's work.
    double trace(const PrimaryRays& rays, long long* hits, std::vector<int>* prims = nullptr);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace reel
