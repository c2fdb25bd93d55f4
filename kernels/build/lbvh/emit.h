/* The hierarchy as BvhNodes (kernels/shared/bvh_node.h): the nodes that no leaf above them
 * swallowed, in breadth-first order, so that the two children of a node stay neighbours and
 * the root is node 0. A leaf's triangles are its sorted range, so the sorted ids are the
 * tree's index array as they stand. The launches:
 *  mark_kept          per level top-down: positions[i] = 1 where no ancestor became a leaf;
 *  visible_count      each work-item counts its chunk's kept nodes;
 *  visible_offsets    one work-item places the chunks;
 *  visible_positions  positions[i] = the kept node's index in the tree, else -1;
 *  emit_nodes         the tree. */
#ifndef REEL_KERNEL_LBVH_EMIT_H
#define REEL_KERNEL_LBVH_EMIT_H

#include "../../shared/bvh_node.h"
#include "../../shared/lbvh_types.h"
#include "item_range.h"

REEL_INLINE void mark_kept_item(const i32 level, __global const LbvhLevel* levels,
                                __global const LbvhNode* nodes,
                                __global const LbvhSummary* summaries, __global i32* positions) {
    const LbvhLevel lv = levels[level];
    const ItemRange r = item_range(lv.start, lv.count);
    for (i32 i = r.begin; i < r.end; ++i) {
        const i32 p = nodes[i].parent;
        positions[i] = p < 0 || (positions[p] && summaries[p].height > 0);
    }
}

REEL_INLINE void visible_count_item(__global const LbvhTotals* totals,
                                    __global const i32* positions, __global i32* partials) {
    const ItemRange r = item_range(0, totals->hierarchy_nodes);
    i32 kept = 0;
    for (i32 i = r.begin; i < r.end; ++i) kept += positions[i];
    partials[get_global_id(0)] = kept;
}

REEL_INLINE void visible_offsets_item(__global i32* partials, const i32 items,
                                      __global LbvhTotals* totals) {
    if (get_global_id(0) == 0) totals->nodes = scan_exclusive_serial(partials, items);
}

REEL_INLINE void visible_positions_item(__global const LbvhTotals* totals,
                                        __global const i32* partials, __global i32* positions) {
    const ItemRange r = item_range(0, totals->hierarchy_nodes);
    i32 next = partials[get_global_id(0)];
    for (i32 i = r.begin; i < r.end; ++i) positions[i] = positions[i] ? next++ : -1;
}

REEL_INLINE void emit_nodes_item(__global const LbvhTotals* totals, __global const LbvhNode* nodes,
                                 __global const LbvhSummary* summaries,
                                 __global const i32* positions, __global BvhNode* out) {
    const ItemRange r = item_range(0, totals->hierarchy_nodes);
    for (i32 i = r.begin; i < r.end; ++i) {
        const i32 at = positions[i];
        if (at < 0) continue;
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
        n.left_or_first = leaf ? node.first : positions[node.child];
        n.count = leaf ? node.last - node.first + 1 : 0;
        out[at] = n;
    }
}

#endif
