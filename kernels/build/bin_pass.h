/* bin_large / bin_medium: the binning pass of the large and medium stages. Each work-group
 * bins one slice of one node (the group map says which) and writes its partial bins; the
 * cross-group merge follows in reduce.h (large) or split.h (both). Each triangle's bin
 * on the three axes is kept in bin_of (by index position), so that the partition knows each
 * side without gathering the box again.
 *
 * A medium node that one group bins alone (most of them: up to REEL_TPG_MEDIUM triangles) is
 * finished by that group at once: its merged bins are in local memory, so it decides the
 * split there and partitions its range while the boxes it just read are still in cache. That
 * skips the partial bins' round trip through global memory, and when every medium node of a
 * level is of one group, the split and partition launches too (bvh/gpu_builder.cpp). */

#ifndef REEL_KERNEL_BIN_PASS_H
#define REEL_KERNEL_BIN_PASS_H

#include "../shared/bin.h"
#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "binning.h"
#include "level_share.h"
#include "partition.h"
#include "split.h"

/* A binning group's local memory: its rows of bins and each work-item's id range (binning.h),
 * and what the partition of a node it finishes needs. */
typedef struct BinPassLocals {
    Bin rows[REEL_BIN_ROWS(REEL_WG_LM) * REEL_BINS3];
    IdRange ids[REEL_WG_LM];
    PartitionLocals partition;
} BinPassLocals;

/* One work-group of bin_large / bin_medium: its slice of the level's group map. */
REEL_INLINE void bin_group(__global const LevelCounters* level, __global const GroupMap* groups,
                           __global const StageTask* stage_tasks, __global const BuildTask* tasks,
                           __global const Aabb* boxes, __global const int* indices,
                           __global Bin* partials, __global IdRange* partial_ids,
                           __global uchar4* bin_of, __global int* wi_counts,
                           const BuildParams params, __global BvhNode* nodes,
                           __global SplitDecision* decisions, __global int* cursors,
                           __global ChildCentroids* child_centroids, __global int* indices_out,
                           __global Aabb* boxes_out, __local BinPassLocals* locals,
                           const int medium) {
    const int item = spread_group(stage_groups(level, medium)); /* level_share.h */
    if (item < 0) return;
    const int g = stage_first_group(level, medium) + item;
    const GroupMap gm = groups[g];
    const StageTask st = stage_tasks[gm.stage_task];
    const BuildTask t = tasks[st.task];
    const int nb = bins_for_count(t.count, params);
    __local Bin* scratch = locals->rows;
    bin_group_share(boxes, indices, gm.begin, gm.end, nb, scratch, locals->ids,
                    bin_mapping_for(t.centroids, nb), bin_of, wi_counts + work_item_counts_at(g));
    if (sole_group_finishes(st, medium)) { /* uniform per group */
        if (get_local_id(0) == 0)
            decide_split(scratch, nb, locals->ids[0], st.task, t, params, nodes, decisions, cursors,
                         child_centroids);
        barrier(CLK_GLOBAL_MEM_FENCE);
        partition_share(g, groups, stage_tasks, tasks, decisions, bin_of, indices, indices_out,
                        boxes, boxes_out, wi_counts, cursors, child_centroids, &locals->partition,
                        params);
        return;
    }
    for (int j = (int)get_local_id(0); j < 3 * nb; j += (int)get_local_size(0))
        partials[g * REEL_BINS3 + j] = scratch[j];
    if (get_local_id(0) == 0) partial_ids[g] = locals->ids[0];
}

#endif
