#pragma once
// A frame's triangles in a fresh device buffer, for the benchmarks (not the per-frame hot path:
// the frame loop reuses its buffers, a benchmark uploads once per frame outside the timings).

#include <span>

#include "bvh/builder.h"
#include "kernels/host/context.h"

namespace reel {

// The triangles on the device with their host copy beside them, as a DeviceBuilder takes them.
DeviceTriangles upload_triangles(ClContext& cl, std::span<const Triangle> triangles);

}  // namespace reel
