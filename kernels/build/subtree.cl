/* The small stage (nodes under small_threshold triangles): each node's whole subtree in one
 * work-item, by build_subtree() of kernels/shared/subtree.h, which the binned-cpu builder
 * runs too. One launch per level and one after the last:
 *  - build_subtrees, before emit_level: builds the subtree over the node's ids and boxes in
 *    place, in the level's input buffers at the node's own range (no other task reads it, at
 *    this level or later: the leaves' sorted ids go straight into the final index array),
 *    into scratch_nodes at 2 * begin (a subtree over n triangles has at most 2n - 1 nodes, so
 *    the tasks' regions are disjoint); emit_level then reserves the subtree's node slots in
 *    its ordered scan;
 *  - place_subtrees, once after the last level: copies every subtree of the build to the slots
 *    its emission reserved (a SubtreeRecord each), local child links made global, and marks
 *    its leaves final for finalize_leaves.
 * One work-item per task and no atomics: the result is the same bytes on every run. */

#include "../shared/subtree.h"

/* Bins per axis a small-stage node may use (BuildSettings::subtree_bins_max()): a work-item's
 * row holds 3 of them, so that a GPU's group of rows fits its local memory. */
#ifndef REEL_SUBTREE_BINS
#define REEL_SUBTREE_BINS REEL_BINS_MAX
#endif

__kernel __attribute__((reqd_work_group_size(REEL_WG_SMALL, 1, 1))) void build_subtrees(
    __global const LevelCounters* level, __global const int* small_tasks,
    __global const BuildTask* tasks, const BuildParams params, __global Aabb* boxes,
    __global int* indices, __global uchar4* bin_of, __global BvhNode* scratch_nodes,
    __global int* out_indices, __global SplitDecision* decisions, __global int* subtree_nodes,
    __global int* max_depth) {
    __local Bin bins[REEL_WG_SMALL * 3 * REEL_SUBTREE_BINS];
    const int k = spread_work_item(level->small_tasks); /* level_share.h */
    if (k < 0) return;                                  /* no barrier follows */
    const int task = small_tasks[k];
    const BuildTask t = tasks[task];
    int deepest = 0;
    subtree_nodes[task] = build_subtree(
        boxes + t.begin, indices + t.begin, (__global u32*)(bin_of + t.begin), t.count, t.centroids,
        t.depth, t.begin, params, scratch_nodes + 2 * t.begin, out_indices + t.begin,
        bins + (int)get_local_id(0) * 3 * REEL_SUBTREE_BINS, &deepest);
    atomic_max(max_depth, deepest); /* a max: the same whatever the order */
    SplitDecision d;
    d.mode = REEL_SPLIT_SUBTREE;
    d.axis = d.position = 0;
    d.left_count = t.count;
    decisions[task] = d;
}

/* After the last level, one work-item per subtree of the whole build: copies its nodes from
 * scratch, local node 0 to its task's node, local node j > 0 to base + j - 1, with local child
 * links made global, and marks them final for finalize_leaves. Every level's subtrees can wait
 * for it: their scratch regions are disjoint (each at twice its own first triangle), nothing
 * else writes scratch, and no later level reads their nodes. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_PLAN, 1, 1))) void place_subtrees(
    const int count, __global const SubtreeRecord* subtrees, __global const BvhNode* scratch_nodes,
    __global BvhNode* nodes, __global int* node_aux) {
    const int i = (int)get_global_id(0);
    if (i >= count) return;
    const SubtreeRecord r = subtrees[i];
    __global const BvhNode* src = scratch_nodes + 2 * r.begin;
    for (int j = 0; j < r.nodes; ++j) {
        BvhNode n = src[j];
        if (n.count == 0) n.left_or_first = r.base + n.left_or_first - 1;
        const int dst = j == 0 ? r.node : r.base + j - 1;
        nodes[dst] = n;
        node_aux[dst] = REEL_AUX_FINAL;
    }
}
