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
 * child[k] >= 0        inner child: index of its Bvh4Node
 * child[k] <  0        leaf child: ~first, the leaf's first triangle in the leaf-ordered
 *                      triangle array (its triangles run up to the one flagged last)
 * count[k]             leaf child: its triangle count; 0 for inner children and empty lanes
 * An empty lane has lower bounds +inf and upper bounds -inf, which every slab test rejects
 * (no lane mask is needed), and child 0. Node 0 is the root. */

#include "cl_compat.h"

typedef struct Bvh4Node {
    f32x4 bounds[6];
    i32 child[4];
    i32 count[4];
} Bvh4Node;

REEL_STATIC_ASSERT(sizeof(Bvh4Node) == 128, bvh4_node_is_128_bytes);

/* Leaf-ordered triangles reuse the Triangle struct (primitive.h): vertex i in v_i.xyz, bit
 * for bit the scene's vertices (the watertight test depends on shared edges being
 * identical), the scene index of the triangle in the bits of v0.w (shading and materials
 * are indexed by it) and v1.w = 1 on the last triangle of a leaf, 0 otherwise. */
#define REEL_LEAF_LAST 1.0f

#endif
