#pragma once
// A BVH in device buffers: what every DeviceBuilder (bvh/builder.h) returns and what the
// tracer reads in place. The host copy (bvh/bvh.h) crosses back only where a caller needs the
// tree itself, and download() is the one place that reads it.

#include "bvh/bvh.h"
#include "kernels/host/context.h"
#include "kernels/host/growing_buffer.h"

namespace reel {

struct DeviceBvh {
    cl::Buffer nodes;        // BvhNode[node_count]
    cl::Buffer tri_indices;  // std::uint32_t[triangles], the leaves' ranges
    int node_count = 0;
    int triangles = 0;
};

// Which arrays download() reads back. The nodes alone give the tree statistics
// (bvh/tree_stats.h), at node_count x 32 bytes.
enum class BvhParts { nodes, nodes_and_indices };

// Blocking reads of `bvh` into a host tree; with BvhParts::nodes its tri_indices stay empty.
Bvh download(ClContext& cl, const DeviceBvh& bvh, BvhParts parts = BvhParts::nodes_and_indices);

// Writes a host tree into `nodes` and `indices` (grown as needed) and describes them.
DeviceBvh upload(ClContext& cl, const Bvh& bvh, GrowingBuffer& nodes, GrowingBuffer& indices);

}  // namespace reel
