#pragma once
// The device builder as the builder tests drive it: host trees out (DownloadingBuilder) with
// the device's launch shape or a chosen one, and the byte comparison they demand against
// binned-cpu.

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "bvh/builder_adapters.h"
#include "bvh/gpu_builder.h"
#include "bvh/tree_stats.h"
#include "kernels/host/growing_buffer.h"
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

// Walks `bvh` depth-first, left child first, and checks that it meets the inner nodes' child
// pairs in increasing order and reaches every node: the numbering both device builders give
// (the paper builder's subtrees, lbvh's whole tree). Returns the inner nodes met.
inline int expect_numbered_depth_first(const Bvh& bvh) {
    std::vector<int> stack = {0};
    int last_pair = 0, inner = 0;
    while (!stack.empty()) {
        const BvhNode& n = bvh.nodes.at(stack.back());
        stack.pop_back();
        if (n.count > 0) continue;
        ++inner;
        EXPECT_EQ(n.left_or_first, last_pair + 1) << "pairs follow the depth-first order";
        last_pair = n.left_or_first + 1;
        stack.push_back(n.left_or_first + 1);
        stack.push_back(n.left_or_first);
    }
    EXPECT_EQ(static_cast<std::size_t>(2 * inner + 1), bvh.nodes.size()) << "every node reached";
    return inner;
}

// The tree statistics `builder` reduces on the device equal the host's over the downloaded
// tree: the counts exactly, the SAH cost but for the order of its sum (depth-first on the host).
inline void expect_device_stats_match(DeviceBuilder& builder, const std::vector<Triangle>& tris,
                                      const BuildSettings& settings) {
    ASSERT_TRUE(shared_context().device_description().fp64) << "PoCL has cl_khr_fp64";
    GrowingBuffer buffer;
    DeviceTriangles input;
    input.buffer = buffer.upload(shared_context(), tris.data(), tris.size() * sizeof(Triangle),
                                 "test triangles");
    input.count = static_cast<int>(tris.size());
    const DeviceBvh d = builder.build(input);
    const TreeStats device = builder.last_tree_stats();
    const TreeStats host = tree_stats(download(shared_context(), d), settings);
    EXPECT_EQ(device.nodes, host.nodes);
    EXPECT_EQ(device.leaves, host.leaves);
    EXPECT_EQ(device.triangles, host.triangles);
    EXPECT_EQ(device.triangles, static_cast<int>(tris.size()));
    EXPECT_EQ(device.max_depth, host.max_depth);
    EXPECT_EQ(device.max_leaf_tris, host.max_leaf_tris);
    EXPECT_DOUBLE_EQ(device.avg_leaf_tris, host.avg_leaf_tris);
    EXPECT_NEAR(device.sah_cost, host.sah_cost, 1e-12 * host.sah_cost);
    EXPECT_EQ(builder.last_tree_stats().sah_cost, device.sah_cost) << "the same bits again";
}

inline bool same_bytes(const Bvh& a, const Bvh& b) {
    return a.nodes.size() == b.nodes.size() && a.tri_indices == b.tri_indices &&
           std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)) == 0;
}

}  // namespace reel::test
