#pragma once
// Host arrays to fresh device buffers, for the benchmarks (not the per-frame hot path: the
// frame loop reuses its buffers, a benchmark uploads once per frame outside the timings).

#include <span>
#include <vector>

#include "bvh/bvh.h"
#include "bvh/gpu_builder.h"
#include "kernels/host/context.h"

namespace reel {

cl::Buffer upload_bytes(ClContext& cl, const void* data, std::size_t bytes, const char* what);

// A host-built tree in device buffers, as the tracer takes the gpu builder's.
DeviceBvh upload_bvh(ClContext& cl, const Bvh& bvh, int triangles);

}  // namespace reel
