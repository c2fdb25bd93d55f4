/* The hierarchy as BvhNodes (kernels/shared/bvh_node.h): the nodes that no leaf above them
 * swallowed, numbered depth-first with a node's two children side by side: the root is node
 * 0, its children 1 and 2, then the left child's subtree, then the right one's. Traversal and
 * the 8-wide layout walk a tree depth-first, so a subtree's nodes are near each other in
 * memory. A leaf's triangles are its sorted range, so the sorted ids are the tree's index
 * array as they stand. The launches:
 *  place_level  per level top-down: where each kept node goes and where its children go, from
 *               its parent's placement and the sizes of the subtrees (summarize.h);
 *  emit_nodes   the tree, over the whole hierarchy at once. */
#ifndef REEL_KERNEL_LBVH_EMIT_H
#define REEL_KERNEL_LBVH_EMIT_H

#include "../../shared/bvh_node.h"
#include "../../shared/lbvh_types.h"
#include "item_range.h"

/* placements[i] = (the node's index in the tree, its children's first index), or (-1, -1) for
 * a node a leaf above it swallowed. A left child's children follow its pair; a right child's
 * follow its left sibling's subtree. */
REEL_INLINE void place_level_item(const i32 level, __global const LbvhLevel* levels,
                                  __global const LbvhNode* nodes,
                                  __global const LbvhSummary* summaries, __global const i32* sizes,
                                  __global int2* placements) {
    const LbvhLevel lv = levels[level];
    const ItemRange r = item_range(lv.start, lv.count);
    for (i32 i = r.begin; i < r.end; ++i) {
        const i32 p = nodes[i].parent;
        if (p < 0) {
            placements[i] = (int2)(0, 1);
            continue;
        }
        const int2 above = placements[p];
        if (above.x < 0 || summaries[p].height == 0) {
            placements[i] = (int2)(-1, -1);
            continue;
        }
        const i32 left = nodes[p].child;
        placements[i] = i == left ? (int2)(above.y, above.y + 2)
                                  : (int2)(above.y + 1, above.y + 1 + sizes[left]);
    }
}

REEL_INLINE void emit_nodes_item(__global const LbvhTotals* totals, __global const LbvhNode* nodes,
                                 __global const LbvhSummary* summaries,
                                 __global const int2* placements, __global BvhNode* out) {
    const ItemRange r = item_range(0, totals->hierarchy_nodes);
    for (i32 i = r.begin; i < r.end; ++i) {
        const int2 at = placements[i];
        if (at.x < 0) continue;
        const LbvhNode node = nodes[i];
        const LbvhSummary s = summaries[i];
        BvhNode n;
        n.min_x = s.lo[0];
        n.min_y = s.lo[1];
        n.min_z = s.lo[2];
        n.max_x = s.hi[0];
        n.max_y = s.hi[1];
        n.max_z = s.hi[2];
        const i32 leaf = s.height == 0;
        n.left_or_first = leaf ? node.first : at.y;
        n.count = leaf ? lbvh_node_count(node) : 0;
        out[at.x] = n;
    }
}

#endif
