#ifndef REEL_SHARED_WIDE_NODE_H
#define REEL_SHARED_WIDE_NODE_H
/* The trace-time BVH: an 8-wide tree derived on the device from the builder's binary tree
 * after every build (kernels/trace/collapse.cl, renderer/trace/wide_layout.h). The builders and
 * DESIGN.md's 32-byte binary layout are unchanged; this layout exists only for traversal.
 *
 * One node holds its up to eight children's boxes as structure-of-arrays lanes, so a single
 * node fetch (four cache lines, adjacent) tests eight boxes with float8 arithmetic, and the
 * tree is about a third as deep as the binary one: a third of the dependent node loads per
 * ray, which is where the binary traversal spent most of its time on PoCL. 8 lanes beat 4 in
 * traversal (fewer node visits, the same cost per visit with 256-bit vectors) at about twice
 * the collapse time (kernels/NOTES.md).
 *
 * bounds[2 * axis][k]     lower bound of child k along axis (x 0, y 1, z 2)
 * bounds[2 * axis + 1][k] upper bound
 * child[k] > 0            inner child: index of its WideNode
 * child[k] < 0            leaf child: ~wide_leaf_payload(), see below
 * child[k] == 0           empty lane (node 0 is the root, never a child); its box has lower
 *                         bounds +inf and upper bounds -inf
 * count[k]                leaf child: its triangle count; 0 otherwise (for tests and tools)
 * Node 0 is the root.
 *
 * Leaves keep the builder's triangle index array (the binary leaf's range [first, first +
 * count) of tri_indices): copying the triangles into leaf order would cost about as much
 * per frame as it saves in traversal (kernels/NOTES.md). A leaf of at most REEL_WIDE_INLINE_COUNT triangles is encoded in the lane
 * itself, so reaching it costs no load; a bigger one (leaf_size or max_leaf_size above 15,
 * or a depth-capped leaf) names its binary leaf node, which traversal reads instead. */

#include "cl_compat.h"

#define REEL_WIDE 8

typedef struct WideNode {
    float bounds[6][REEL_WIDE];
    i32 child[REEL_WIDE];
    i32 count[REEL_WIDE];
} WideNode;

REEL_STATIC_ASSERT(sizeof(WideNode) == 256, wide_node_is_256_bytes);

/* Payload of a leaf lane: (first << 4) | (count - 1) for count <= 15, else
 * (binary leaf node << 4) | 15. Both fields then need 27 bits, hence the triangle limit
 * (node indices of a binary tree stay below twice the triangle count). */
#define REEL_WIDE_INLINE_COUNT 15
#define REEL_WIDE_BIG_LEAF 15
#define REEL_WIDE_MAX_TRIANGLES (1 << 26)

REEL_INLINE i32 wide_leaf_payload(i32 first, i32 count, i32 binary_node) {
    return count <= REEL_WIDE_INLINE_COUNT ? (first << 4) | (count - 1)
                                           : (binary_node << 4) | REEL_WIDE_BIG_LEAF;
}

#endif
