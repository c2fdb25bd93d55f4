/* A level's kernels may be launched for upper bounds of its work: with overlap_levels the host
 * sizes level L + 1 from the counts of level L, before level L has planned it, so that it
 * never waits for a level's counts between two levels (bvh/gpu_builder.cpp); otherwise the
 * launch is exact. Either way every kernel reads the exact counts of its level from the
 * device's LevelCounters here, and the groups or work-items without work return at once (a
 * group returns as a whole: before any barrier). */
#ifndef REEL_KERNEL_LEVEL_SHARE_H
#define REEL_KERNEL_LEVEL_SHARE_H

#include "../shared/build_types.h"

/* The item of launched group (or work-item) j of `launched`, of which `count` <= launched
 * have work, or -1 for one without: the items are spread evenly over the launch, in order.
 * PoCL deals each of its threads a contiguous run of a launch's groups, so with the work at
 * the front one thread would get all of it. j owns item floor(j * count / launched) when the
 * next j's is another. */
REEL_INLINE int spread_item(const int j, const int count, const int launched) {
    const long lo = (long)j * count / launched, next = (long)(j + 1) * count / launched;
    return next > lo ? (int)lo : -1;
}

REEL_INLINE int spread_group(const int count) {
    return spread_item((int)get_group_id(0), count, (int)get_num_groups(0));
}

REEL_INLINE int spread_work_item(const int count) {
    return spread_item((int)get_global_id(0), count, (int)get_global_size(0));
}

/* A stage's binning groups come after those of the stages before it in the group map, as its
 * stage tasks do in stage_tasks: large first, then medium. */
REEL_INLINE int stage_first_group(__global const LevelCounters* level, const int medium) {
    return medium ? level->large_groups : 0;
}

REEL_INLINE int stage_groups(__global const LevelCounters* level, const int medium) {
    return medium ? level->medium_groups : level->large_groups;
}

REEL_INLINE int stage_first_task(__global const LevelCounters* level, const int medium) {
    return medium ? level->large_tasks : 0;
}

REEL_INLINE int stage_tasks_of(__global const LevelCounters* level, const int medium) {
    return medium ? level->medium_tasks : level->large_tasks;
}

/* Whether a node's single binning group finishes it (split and partition) itself: medium
 * nodes of one group (bin_pass.h); the split and partition kernels skip them. */
REEL_INLINE int sole_group_finishes(const StageTask st, const int medium) {
    return medium && st.groups == 1;
}

#endif
