#pragma once
// The trace-time layout: an 8-wide BVH derived on the device from the builder's binary BVH
// (kernels/shared/wide_node.h, kernels/trace/collapse.cl). The builders keep DESIGN.md's
// 32-byte binary layout; traversal reads this tree plus the binary tree's tri_indices (and
// its nodes for leaves of more than 15 triangles).
//
// Per frame: one collapse_plan + collapse_emit launch pair per level of the wide tree; the
// host reads back one int per level, the next level's size, as the builder reads its level
// counters. No tree data crosses to the host. The result is a function of the binary tree
// alone (byte-identical for identical input).

#include <vector>

#include "bvh/device_bvh.h"
#include "kernels/host/context.h"

namespace reel {

struct DeviceWideBvh {
    cl::Buffer nodes;  // WideNode[node_count]
    int node_count = 0;
};

class WideLayout {
  public:
    explicit WideLayout(ClContext& cl);

    // Derives the layout of `bvh`. The returned buffer belongs to this object and is
    // overwritten by the next convert(). An empty BVH gives an empty layout. Throws Error
    // beyond REEL_WIDE_MAX_TRIANGLES (67M) triangles and InternalError when the tree is not
    // a tree (more wide nodes than a binary tree of its size can give).
    const DeviceWideBvh& convert(const DeviceBvh& bvh);

    // Device time of the last convert(), from profiling events, and its tree depth.
    double last_ms() const { return last_ms_; }
    int last_levels() const { return last_levels_; }

  private:
    void reserve(int node_count);

    ClContext& cl_;
    cl::Kernel plan_, emit_;
    int node_capacity_ = -1;
    cl::Buffer queues_[2], sets_, item_inner_, group_inner_, next_size_;
    DeviceWideBvh result_;
    double last_ms_ = 0;
    int last_levels_ = 0;
};

}  // namespace reel
