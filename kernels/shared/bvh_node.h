#ifndef REEL_SHARED_BVH_NODE_H
#define REEL_SHARED_BVH_NODE_H
/* The 32-byte BVH node shared by every builder and by traversal (DESIGN.md "BVH layout").
 * count == 0: inner node, children at left_or_first and left_or_first + 1.
 * count >  0: leaf of `count` triangles starting at left_or_first in the reordered
 *             triangle index array. Node 0 is the root. */

#include "primitive.h"

typedef struct BvhNode {
    float min_x, min_y, min_z;
    i32 left_or_first;
    float max_x, max_y, max_z;
    i32 count;
} BvhNode;

REEL_STATIC_ASSERT(sizeof(BvhNode) == 32, bvh_node_is_32_bytes);

REEL_INLINE i32 bvh_node_is_leaf(BvhNode node) { return node.count > 0; }

/* Only the box: a node's box and its links are written at different times (by the pass that
 * merges its bins, and by the one that emits its level). */
REEL_INLINE void bvh_node_set_box(REEL_GLOBAL BvhNode* n, Aabb b) {
    n->min_x = b.lo.x;
    n->min_y = b.lo.y;
    n->min_z = b.lo.z;
    n->max_x = b.hi.x;
    n->max_y = b.hi.y;
    n->max_z = b.hi.z;
}

#endif
