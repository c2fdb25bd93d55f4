/* split_large / split_medium: one work-group per node. Merges the node's partial bins (the
 * reduced ones for large nodes, the per-group ones for medium nodes: "one reduction
 * iteration"), writes the node's box, and runs the SAH split search over all three axes on
 * the device. The partition cursors start at both ends of the node's range, and the
 * children's centroid bounds, which the partition gathers, start empty. A medium node that
 * one group bins alone was split by that group already (bin_pass.h) and is skipped. */
#ifndef REEL_KERNEL_SPLIT_H
#define REEL_KERNEL_SPLIT_H

#include "../shared/bin.h"
#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "../shared/sah.h"
#include "binning.h"
#include "child_centroids.h"
#include "level_share.h"

/* By one work-item, over a node's merged bins: its box, its split, its partition cursors at
 * both ends of its range and its children's centroid bounds empty. */
REEL_INLINE void decide_split(__local const Bin* merged, const int nb, const IdRange id_range,
                              const int task, const BuildTask t, const BuildParams params,
                              __global BvhNode* nodes, __global SplitDecision* decisions,
                              __global int* cursors, __global ChildCentroids* child_centroids) {
    const Aabb box = bins_total_box(merged, nb);
    bvh_node_set_box(&nodes[t.node], box);
    decisions[task] =
        choose_split(merged, nb, id_range, box, t.centroids, t.count, t.depth, params);
    cursors[2 * task] = t.begin;
    cursors[2 * task + 1] = t.begin + t.count;
    child_centroids_clear(&child_centroids[task]);
}

REEL_INLINE void split_stage_task(const int stage_index, __global const StageTask* stage_tasks,
                                  __global const BuildTask* tasks,
                                  __global const Bin* group_partials,
                                  __global const IdRange* group_ids, __global const Bin* reduced,
                                  __global const IdRange* reduced_ids, const BuildParams params,
                                  __global BvhNode* nodes, __global SplitDecision* decisions,
                                  __global int* cursors, __global ChildCentroids* child_centroids,
                                  __local Bin* merged, const int medium) {
    const StageTask st = stage_tasks[stage_index];
    if (sole_group_finishes(st, medium)) return; /* uniform per group */
    const BuildTask t = tasks[st.task];
    const int from_reduced = st.reduced > 0;
    __global const Bin* src = from_reduced ? reduced : group_partials;
    __global const IdRange* src_ids = from_reduced ? reduced_ids : group_ids;
    const int first = from_reduced ? st.first_reduced : st.first_group;
    const int n = from_reduced ? st.reduced : st.groups;
    const int nb = bins_for_count(t.count, params);
    for (int j = (int)get_local_id(0); j < 3 * nb; j += (int)get_local_size(0)) {
        Bin acc = src[first * REEL_BINS3 + j];
        for (int p = first + 1; p < first + n; ++p) acc = bin_merge(acc, src[p * REEL_BINS3 + j]);
        merged[j] = acc;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    if (get_local_id(0) == 0) {
        IdRange id_range = src_ids[first];
        for (int p = first + 1; p < first + n; ++p) id_range = id_range_merge(id_range, src_ids[p]);
        decide_split(merged, nb, id_range, st.task, t, params, nodes, decisions, cursors,
                     child_centroids);
    }
}

/* One work-group of split_large / split_medium: the level's stage task it is given. */
REEL_INLINE void split_group(__global const LevelCounters* level,
                             __global const StageTask* stage_tasks, __global const BuildTask* tasks,
                             __global const Bin* group_partials, __global const IdRange* group_ids,
                             __global const Bin* reduced, __global const IdRange* reduced_ids,
                             const BuildParams params, __global BvhNode* nodes,
                             __global SplitDecision* decisions, __global int* cursors,
                             __global ChildCentroids* child_centroids, __local Bin* merged,
                             const int medium) {
    const int item = spread_group(stage_tasks_of(level, medium)); /* level_share.h */
    if (item < 0) return;
    split_stage_task(stage_first_task(level, medium) + item, stage_tasks, tasks, group_partials,
                     group_ids, reduced, reduced_ids, params, nodes, decisions, cursors,
                     child_centroids, merged, medium);
}

#endif
