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

// Small stage thresholds and slices so that modest inputs exercise all three stages, the
// cross-group reduction, many groups per node and many planning groups per level.
inline GpuLaunchShape small_slices(GpuLaunchShape shape) {
    shape.tris_per_group_large = 300;
    shape.tris_per_group_medium = 100;
    shape.reduce_fanin = 4;
    shape.plan_tasks_per_group = 5;
    return shape;
}

inline GpuLaunchShape small_slices() {
    return small_slices(GpuLaunchShape::for_device(shared_context().device_description()));
}

inline BuildSettings stage_settings() {
    BuildSettings s;
    s.large_threshold = 2000;
    s.small_threshold = 64;
    return s;
}

inline bool same_bytes(const Bvh& a, const Bvh& b) {
    return a.nodes.size() == b.nodes.size() && a.tri_indices == b.tri_indices &&
           std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)) == 0;
}

}  // namespace reel::test
