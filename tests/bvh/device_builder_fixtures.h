#pragma once
// The device builder as the builder tests drive it: host trees out (DownloadingBuilder) with
// the device's launch shape or a chosen one, and the byte comparison they demand against
// binned-cpu.

#include <cstring>
#include <memory>

#include "bvh/builder_adapters.h"
#include "bvh/gpu_builder.h"
#include "tests/support/shared_context.h"

namespace reel::test {

inline DownloadingBuilder gpu_builder(const BuildSettings& settings) {
    return DownloadingBuilder(shared_context(),
                              std::make_unique<GpuBuilder>(shared_context(), settings));
}

inline DownloadingBuilder gpu_builder(const BuildSettings& settings, const GpuLaunchShape& shape) {
    return DownloadingBuilder(shared_context(),
                              std::make_unique<GpuBuilder>(shared_context(), settings, shape));
}

inline bool same_bytes(const Bvh& a, const Bvh& b) {
    return a.nodes.size() == b.nodes.size() && a.tri_indices == b.tri_indices &&
           std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)) == 0;
}

}  // namespace reel::test
