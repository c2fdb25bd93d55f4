#pragma once
// What one level's launches of the device builder are sized for: its exact counts, or, with
// GpuLaunchShape::overlap_levels, upper bounds that the counts of the level above give, so that
// the host can queue level L + 1 while level L still runs and read each level's counts one
// level behind (bvh/gpu_builder.cpp). The kernels read their exact counts on the device and
// the groups without work return (kernels/build/level_share.h).

#include "bvh/build_settings.h"
#include "bvh/gpu_launch_shape.h"
#include "kernels/shared/build_types.h"

namespace reel {

struct LevelGrid {
    int tasks = 0;
    int large_tasks = 0, large_groups = 0, reduce_groups = 0;
    int medium_tasks = 0, medium_groups = 0;
    // Whether a medium task may span several binning groups, so that split_medium and
    // partition_medium must run (a medium task of one group is finished by it).
    bool medium_spans_groups = false;

    // Sized exactly for a level whose counts are known.
    static LevelGrid exact(const LevelCounters& level);

    // Upper bounds for the level below `level`, whose exact counts are given: only its large
    // and medium tasks have children (two at most, each with fewer triangles, and only a
    // large task's can be large), and their triangles are among theirs. Clamped to the
    // builder's capacities, which the exact counts never pass (an overflow empties the level).
    struct Capacities {
        int tasks = 0, groups = 0;
    };
    static LevelGrid below(const LevelCounters& level, const GpuLaunchShape& shape,
                           const BuildSettings& settings, Capacities capacity);

    // Whether every count of `level` is within these sizes.
    bool covers(const LevelCounters& level) const;
};

}  // namespace reel
