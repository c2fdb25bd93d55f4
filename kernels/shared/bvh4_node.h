#ifndef REEL_SHARED_BVH4_NODE_H
#define REEL_SHARED_BVH4_NODE_H
/* The trace-time BVH: a 4-wide tree derived on the device from the builder's binary tree
 * after every build (kernels/trace/collapse.cl, renderer/bvh4_layout.h). The builders and
 * DESIGN.md's 32-byte binary layout are unchanged; this layout exists only for traversal.
 *
 * One node holds its up to four children's boxes as structure-of-arrays lanes, so a single
 * node fetch (two cache lines) tests four boxes with float4 arithmetic, and the tree is
 * about half as deep as the binary one: half the dependent node loads per ray, which is
 * where the binary traversal spent most of its time on PoCL.
 *
 * bounds[2 * axis]     lower bound of the four children along axis (x 0, y 1, z 2)
 * bounds[2 * axis + 1] upper bound
 * child[k] > 0         inner child: index of its Bvh4Node
 * child[k] < 0         leaf child: ~bvh4_leaf_payload(), see below
 * child[k] == 0        empty lane (node 0 is the root, never a child); its box has lower
 *                      bounds +inf and upper bounds -inf
 * count[k]             leaf child: its triangle count; 0 otherwise (for tests and tools)
 * Node 0 is the root.
 *
 * Leaves keep the builder's triangle index array (the binary leaf's range [first, first +
 * count) of tri_indices): copying the triangles into leaf order would cost about as much
 * per frame as it saves in traversal (measured: 20 ms per 1M triangles against a 0-10%
 * faster trace). A leaf of at most REEL_BVH4_INLINE_COUNT triangles is encoded in the lane
 * itself, so reaching it costs no load; a bigger one (leaf_size or max_leaf_size above 15,
 * or a depth-capped leaf) names its binary leaf node, which traversal reads instead. */

#include "cl_compat.h"

typedef struct Bvh4Node {
    f32x4 bounds[6];
    i32 child[4];
    i32 count[4];
} Bvh4Node;

REEL_STATIC_ASSERT(sizeof(Bvh4Node) == 128, bvh4_node_is_128_bytes);

/* Payload of a leaf lane: (first << 4) | (count - 1) for count <= 15, else
 * (binary leaf node << 4) | 15. Both fields then need 27 bits, hence the triangle limit
 * (node indices of a binary tree stay below twice the triangle count). */
#define REEL_BVH4_INLINE_COUNT 15
#define REEL_BVH4_BIG_LEAF 15
#define REEL_BVH4_MAX_TRIANGLES (1 << 26)

REEL_INLINE i32 bvh4_leaf_payload(i32 first, i32 count, i32 binary_node) {
    return count <= REEL_BVH4_INLINE_COUNT ? (first << 4) | (count - 1)
                                           : (binary_node << 4) | REEL_BVH4_BIG_LEAF;
}

#endif
