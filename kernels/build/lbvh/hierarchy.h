/* The hierarchy over the sorted codes, top-down, one level per three launches: level_count
 * (each work-item counts the nodes of its chunk that split), level_offsets (one work-item
 * places each chunk's children, and sizes the next level), level_write (the splits).
 *
 * A node splits where the highest bit in which its first and last codes differ turns from 0
 * to 1 (Karras, HPG 2012, taken top-down); a node of equal codes splits in the middle. A node
 * of at most leaf_size triangles, or at the depth cap, stays a leaf. */
#ifndef REEL_KERNEL_LBVH_HIERARCHY_H
#define REEL_KERNEL_LBVH_HIERARCHY_H

#include "../../shared/build_params.h"
#include "../../shared/lbvh_types.h"
#include "item_range.h"

/* Depths run from 0 at the root to max_depth - 1 (traversal stacks hold max_depth entries). */
REEL_INLINE i32 lbvh_splits(const LbvhNode node, const i32 level, const BuildParams params) {
    return lbvh_node_count(node) > params.leaf_size && level + 1 < params.max_depth;
}

/* The last sorted position of the left child. The codes of [first, last] share every bit above
 * the highest one in which they differ and are sorted, so that bit is 0 up to some position
 * and 1 after it: a binary search finds where. `pairs` are the sorted (code, id) pairs. */
REEL_INLINE u32 pair_code(const ulong pair) { return (u32)(pair >> 32); }

REEL_INLINE i32 lbvh_split_position(__global const ulong* pairs, const i32 first, const i32 last) {
    const u32 a = pair_code(pairs[first]), b = pair_code(pairs[last]);
    if (a == b) return first + (last - first) / 2;
    const u32 bit = 1u << (31 - clz(a ^ b));
    i32 lo = first, hi = last; /* the code at lo has the bit clear, the code at hi set */
    while (hi - lo > 1) {
        const i32 mid = lo + (hi - lo) / 2;
        if (pair_code(pairs[mid]) & bit)
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

REEL_INLINE void lbvh_root_item(const i32 n, __global LbvhNode* nodes, __global LbvhLevel* levels) {
    if (get_global_id(0) != 0) return;
    LbvhNode root;
    root.first = 0;
    root.last = n - 1;
    root.child = -1;
    root.parent = -1;
    nodes[0] = root;
    levels[0].start = 0;
    levels[0].count = 1;
}

REEL_INLINE void level_count_item(const i32 level, __global const LbvhLevel* levels,
                                  __global const LbvhNode* nodes, const BuildParams params,
                                  __global i32* partials) {
    const LbvhLevel lv = levels[level];
    const ItemRange r = item_range(lv.start, lv.count);
    i32 splits = 0;
    for (i32 i = r.begin; i < r.end; ++i) splits += lbvh_splits(nodes[i], level, params);
    partials[get_global_id(0)] = splits;
}

/* Level `level + 1` follows this one in the node array and holds two children per split. */
REEL_INLINE void level_offsets_item(const i32 level, __global LbvhLevel* levels,
                                    __global i32* partials, const i32 items,
                                    __global LbvhTotals* totals) {
    if (get_global_id(0) != 0) return;
    const LbvhLevel lv = levels[level];
    const i32 splits = scan_exclusive_serial(partials, items);
    LbvhLevel next;
    next.start = lv.start + lv.count;
    next.count = 2 * splits;
    levels[level + 1] = next;
    totals->hierarchy_nodes = next.start + next.count;
}

REEL_INLINE void level_write_item(const i32 level, __global const LbvhLevel* levels,
                                  __global const ulong* pairs, __global const i32* partials,
                                  const BuildParams params, __global LbvhNode* nodes) {
    const LbvhLevel lv = levels[level];
    const i32 next_start = levels[level + 1].start;
    const ItemRange r = item_range(lv.start, lv.count);
    i32 child = next_start + 2 * partials[get_global_id(0)];
    for (i32 i = r.begin; i < r.end; ++i) {
        const LbvhNode node = nodes[i];
        if (!lbvh_splits(node, level, params)) continue;
        const i32 split = lbvh_split_position(pairs, node.first, node.last);
        LbvhNode left, right;
        left.first = node.first;
        left.last = split;
        right.first = split + 1;
        right.last = node.last;
        left.child = right.child = -1;
        left.parent = right.parent = i;
        nodes[child] = left;
        nodes[child + 1] = right;
        nodes[i].child = child;
        child += 2;
    }
}

#endif
