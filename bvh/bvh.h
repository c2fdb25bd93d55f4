#pragma once
// A built BVH on the host: the node array (kernels/shared/bvh_node.h) and the triangle
// indices its leaves point into. Every builder returns this, so validation, metrics and
// traversal do not care who built it.

#include <cstdint>
#include <vector>

#include "kernels/shared/aabb.h"
#include "kernels/shared/bvh_node.h"

namespace reel {

struct Bvh {
    std::vector<BvhNode> nodes;              // nodes[0] is the root
    std::vector<std::uint32_t> tri_indices;  // leaf ranges index this; each triangle once
};

inline Aabb node_box(const BvhNode& n) {
    return Aabb{{n.min_x, n.min_y, n.min_z, 0.0f}, {n.max_x, n.max_y, n.max_z, 0.0f}};
}

inline void set_node_box(BvhNode& n, const Aabb& box) { bvh_node_set_box(&n, box); }

}  // namespace reel
