#pragma once
// The Morton-order device builder ("lbvh"): a linear BVH in the manner of Karras (HPG 2012),
// with the SAH deciding the leaves. Every stage runs on the device with no host round trip
// but the one that reads the totals at the end:
//  1. per-triangle boxes and the root's centroid bounds (kernels/build/bounds.h, shared with
//     the paper's builder);
//  2. a 30-bit Morton code per centroid, and a stable radix sort of (code, id) pairs;
//  3. the hierarchy top-down, one level per launch triple: each node splits where the
//     highest differing bit of its codes turns, a run of equal codes in the middle;
//  4. bottom-up, one launch per level: boxes, and the SAH's choice of where to stop;
//  5. top-down, one launch per level: where each node no leaf swallowed goes, depth-first with
//     a node's children side by side; then one launch writes them as BvhNodes.
// Trees are byte-identical run to run. The levels are queued for the deepest a tree can be
// (30 code bits plus ceil(log2 n), bvh.max_depth at most); levels past the tree's own
// depth find no nodes and cost a launch each. See kernels/build/lbvh.cl.

#include <string>
#include <vector>

#include "bvh/builder.h"
#include "bvh/device_tree_stats.h"
#include "kernels/host/context.h"
#include "kernels/shared/lbvh_types.h"

namespace reel {

inline constexpr const char* kLbvhBuilder = "lbvh";

// Every launch of the builder has the same groups x work-items, whatever its work: each
// work-item takes one contiguous chunk (kernels/build/lbvh/item_range.h).
struct LbvhLaunchShape {
    int work_group = 8;  // PoCL's preferred multiple; a CPU runs a group's items one by one
    int groups = 16;

    int items() const { return work_group * groups; }
    // The -D switches of kernels/build/lbvh.cl.
    std::string defines() const;
    // Two groups per compute unit at least, so that every thread of a CPU device has work.
    static LbvhLaunchShape for_device(const DeviceDescription& device);
};

// The builder's device arrays, sized for the largest frame so far.
struct LbvhBuffers {
    int triangles = 0;                    // the capacity
    cl::Buffer boxes;                     // Aabb[n], by triangle id
    cl::Buffer bounds_partials;           // Bounds6[groups]
    cl::Buffer root_box, root_centroids;  // Aabb
    cl::Buffer first_bad;                 // int: the first non-finite triangle, or n
    cl::Buffer pairs[2];                  // ulong (code << 32 | id)[n], the sort's ping-pong
    cl::Buffer ids;                       // int[n]: the sorted ids, the tree's index array
    cl::Buffer digit_counts;              // int[256 * items]
    cl::Buffer partials;                  // int[items]
    cl::Buffer levels;                    // LbvhLevel[levels + 1]
    cl::Buffer hierarchy;                 // LbvhNode[2n - 1]
    cl::Buffer summaries;                 // LbvhSummary[2n - 1]
    cl::Buffer sizes;                     // int[2n - 1]: BvhNodes under each node
    cl::Buffer placements;                // int2[2n - 1]: (node index, children's index)
    cl::Buffer nodes;                     // BvhNode[2n - 1], the tree
    cl::Buffer totals;                    // LbvhTotals

    LbvhBuffers() = default;
    LbvhBuffers(ClContext& cl, int n, int levels, const LbvhLaunchShape& shape);
};

class LbvhBuilder : public DeviceBuilder {
  public:
    LbvhBuilder(ClContext& cl, const BuildSettings& settings);
    LbvhBuilder(ClContext& cl, const BuildSettings& settings, const LbvhLaunchShape& shape);

    const char* name() const override { return kLbvhBuilder; }
    // Builds over the triangles in triangles.buffer (the host copy is not read).
    DeviceBvh build(const DeviceTriangles& triangles) override;
    // Reduced on the device where it can (bvh/device_tree_stats.h).
    TreeStats last_tree_stats() override;
    // One read of the device's level records, level_limit(n) of them (the levels past the
    // tree's depth hold 0).
    std::vector<int> last_level_nodes() override;

    // The levels a build over n > 0 triangles queues: one past the deepest split it can make.
    int level_limit(int n) const;

  private:
    // The program's kernels, in launch order (kernels/build/lbvh.cl).
    struct Kernels {
        cl::Kernel prim_bounds, reduce_bounds, morton_codes;
        cl::Kernel radix_count, radix_offsets, radix_scatter;
        cl::Kernel lbvh_root, level_count, level_offsets, level_write, summarize_level;
        cl::Kernel place_level, emit_nodes;
    };

    void launch(const cl::Kernel& kernel);
    void launch_bounds(const cl::Buffer& triangles, int n);
    void launch_sort(int n);
    void launch_hierarchy(int n, const BuildParams& params);
    void launch_emit(int n);

    ClContext& cl_;
    BuildSettings settings_;
    LbvhLaunchShape shape_;
    Kernels kernels_;
    LbvhBuffers buffers_;
    std::vector<cl::Event> launches_;
    DeviceTreeStats stats_;
    DeviceBvh last_;
    int last_depth_ = 0;  // the last tree's deepest node: its root's height
};

}  // namespace reel
