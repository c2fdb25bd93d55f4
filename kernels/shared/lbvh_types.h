#ifndef REEL_SHARED_LBVH_TYPES_H
#define REEL_SHARED_LBVH_TYPES_H
/* The records of the Morton-order builder ("lbvh", bvh/lbvh_builder.h, kernels/build/lbvh.cl).
 * Its hierarchy is built top-down one level per launch over the Morton-sorted triangles, so
 * every node covers a contiguous range of sorted positions, and its nodes lie in breadth-first
 * order: a node's two children are neighbours, as in BvhNode. */

#include "primitive.h"

/* One node of the hierarchy over sorted positions [first, last]. `child` is its first child's
 * index (the second is child + 1), -1 while it has none; `parent` is -1 for the root. */
typedef struct LbvhNode {
    i32 first, last;
    i32 child;
    i32 parent;
} LbvhNode;

/* The hierarchy nodes of one level: [start, start + count). */
typedef struct LbvhLevel {
    i32 start, count;
} LbvhLevel;

/* A hierarchy node as the bottom-up pass decided it: its box, and `cost`, the SAH cost of the
 * subtree it roots as emitted, in areas scaled by the root's largest extent
 * (kernels/shared/sah.h). `height` is 0 for a node emitted as one leaf of all its triangles,
 * else one more than its taller child's. 32 bytes, not an Aabb's 48 with these: the pass is
 * bound by the bytes it moves. */
typedef struct LbvhSummary {
    float lo[3], hi[3];
    float cost;
    i32 height;
} LbvhSummary;

/* What the whole build counted: the hierarchy nodes written. */
typedef struct LbvhTotals {
    i32 hierarchy_nodes;
    i32 pad0, pad1, pad2;
} LbvhTotals;

REEL_STATIC_ASSERT(sizeof(LbvhNode) == 16, lbvh_node_is_16_bytes);
REEL_STATIC_ASSERT(sizeof(LbvhLevel) == 8, lbvh_level_is_8_bytes);
REEL_STATIC_ASSERT(sizeof(LbvhSummary) == 32, lbvh_summary_is_32_bytes);
REEL_STATIC_ASSERT(sizeof(LbvhTotals) == 16, lbvh_totals_is_16_bytes);

/* Triangles of a hierarchy node. */
REEL_INLINE i32 lbvh_node_count(LbvhNode node) { return node.last - node.first + 1; }

/* The radix sort's digit: a pass sorts by this many bits of the code (kernels/build/lbvh/
 * radix_sort.h); the host queues ceil(REEL_LBVH_CODE_BITS / REEL_RADIX_BITS) passes and sizes
 * the digit counts by REEL_RADIX_DIGITS. */
#define REEL_RADIX_BITS 8
#define REEL_RADIX_DIGITS (1 << REEL_RADIX_BITS)

/* Morton codes have 10 bits an axis, and a split either drops the highest bit in which a
 * node's codes differ or, among equal codes, halves the node: no path is longer than this
 * plus ceil(log2(n)) splits. */
#define REEL_LBVH_CODE_BITS 30

#endif
