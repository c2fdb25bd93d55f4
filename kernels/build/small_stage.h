/* The small stage: every node under small_threshold triangles is recorded by the emission
 * that made it (a SubtreeRecord, plan.h) and never becomes a task. After the
 * last level two launches finish all of them:
 *  - build_subtrees, one work-item per subtree: its whole subtree by build_subtree() of
 *    kernels/shared/subtree.h, which the binned-cpu builder runs too, over the node's ids and
 *    boxes in place, in the ping-pong buffers its level left them in (no later level touches
 *    a subtree's range, and the leaves' sorted ids go straight into the final index array),
 *    into scratch_nodes at 2 * begin (a subtree over n triangles has at most 2n - 1 nodes, so
 *    the regions are disjoint);
 *  - place_subtrees: copies each to its slots, its root to its node and the rest after the
 *    levels' nodes and the subtrees' before it, in record order, local child links made
 *    global, and marks them final for finalize_leaves.
 * So the levels wait for no subtree, a level of small nodes alone is not run at all, and one
 * launch holds every subtree of the build, thousands on a GPU, instead of one launch a level.
 * One work-item per subtree and no atomics but the depth maximum: the same bytes on every
 * run. */

#ifndef REEL_KERNEL_SMALL_STAGE_H
#define REEL_KERNEL_SMALL_STAGE_H

#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "../shared/subtree.h"
#include "group_scan.h"
#include "plan.h"

/* Bins per axis a small-stage node may use (BuildSettings::subtree_bins_max()): a work-item's
 * row holds 3 of them, so that a GPU's group of rows fits its local memory. */
#ifndef REEL_SUBTREE_BINS
#define REEL_SUBTREE_BINS REEL_BINS_MAX
#endif

/* build_subtrees: subtree i, by work-item i; `bins` is its row of 3 * REEL_SUBTREE_BINS. */
REEL_INLINE void build_subtree_item(const int i, __global const SubtreeRecord* subtrees,
                                    const BuildParams params, __global Aabb* boxes0,
                                    __global Aabb* boxes1, __global int* indices0,
                                    __global int* indices1, __global uchar4* bin_of,
                                    __global BvhNode* scratch_nodes, __global int* out_indices,
                                    __global int* subtree_nodes, __global BuildTotals* totals,
                                    __local Bin* bins) {
    const SubtreeRecord r = subtrees[i];
    const BuildTask t = r.task;
    __global Aabb* boxes = (r.parity ? boxes1 : boxes0) + t.begin;
    __global int* indices = (r.parity ? indices1 : indices0) + t.begin;
    int deepest = 0;
    subtree_nodes[i] = build_subtree(
        boxes, indices, (__global u32*)(bin_of + t.begin), t.count, t.centroids, t.depth, t.begin,
        params, scratch_nodes + 2 * t.begin, out_indices + t.begin, bins, &deepest);
    atomic_max(&totals->max_depth, deepest); /* a max: the same whatever the order */
}

/* After build_subtrees, REEL_PLAN_TASKS subtrees a group, each work-item a contiguous share
 * of them: subtree i's root goes to its task's node, its other nodes to the slots after the
 * levels' `level_nodes` and after those of the subtrees before it. A group finds where its
 * subtrees start by summing the node counts of all subtrees before it (there are only
 * subtrees / REEL_PLAN_TASKS groups), as the plan kernels find their output. The last group
 * writes the build's node count. */
REEL_INLINE void place_subtrees_group(const int count, const int level_nodes,
                                      __global const SubtreeRecord* subtrees,
                                      __global const int* subtree_nodes,
                                      __global const BvhNode* scratch_nodes,
                                      __global BvhNode* nodes, __global int* node_aux,
                                      __global BuildTotals* totals, __local int2* buf) {
    const int first = (int)get_group_id(0) * REEL_PLAN_TASKS;
    int before = 0;
    for (int j = (int)get_local_id(0); j < first; j += REEL_WG_PLAN) before += subtree_nodes[j] - 1;
    const int2 share = group_tasks(count); /* plan.h */
    int mine = 0;
    for (int i = share.x; i < share.y; ++i) mine += subtree_nodes[i] - 1;
    /* x: nodes of the subtrees before the group, y: of the work-item's own. One scan of int2
     * pairs, as the partition scans its sides: two scalar int scans in a row here gave wrong
     * sums on PoCL (kernels/NOTES.md). */
    const Int2Scan placed = group_scan_int2(buf, (int2)(before, mine));
    const int group_base = level_nodes + placed.total.x;
    int base = group_base + placed.before.y;
    for (int i = share.x; i < share.y; ++i) {
        const BuildTask t = subtrees[i].task;
        const int used = subtree_nodes[i];
        __global const BvhNode* src = scratch_nodes + 2 * t.begin;
        for (int j = 0; j < used; ++j) {
            BvhNode n = src[j];
            if (n.count == 0) n.left_or_first = base + n.left_or_first - 1;
            const int dst = j == 0 ? t.node : base + j - 1;
            nodes[dst] = n;
            node_aux[dst] = REEL_AUX_FINAL;
        }
        base += used - 1;
    }
    if (get_group_id(0) == get_num_groups(0) - 1 && get_local_id(0) == 0)
        totals->nodes = group_base + placed.total.y;
}

#endif
