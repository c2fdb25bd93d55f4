#pragma once
// How many kernels of kernels/build/lbvh.cl one lbvh build queues, stage by stage: the one
// description that the builder (bvh/lbvh_builder.cpp) launches by and that reel bench's GPU
// time model counts (renderer/bench/lbvh_time_model.h), so the two cannot drift apart.

#include "kernels/shared/lbvh_types.h"

namespace reel {

// The radix sort's passes: REEL_RADIX_BITS of the code each (kernels/build/lbvh/radix_sort.h).
inline constexpr int kLbvhSortPasses =
    (REEL_LBVH_CODE_BITS + REEL_RADIX_BITS - 1) / REEL_RADIX_BITS;
static_assert(kLbvhSortPasses % 2 == 0, "the sorted pairs must end in pairs[0]");
// radix_count, radix_offsets, radix_scatter.
inline constexpr int kLbvhLaunchesPerSortPass = 3;
// level_count, level_offsets, level_write: every level but the last splits into the next.
inline constexpr int kLbvhLaunchesPerHierarchyLevel = 3;

// The levels a build over n > 0 triangles queues: one past the deepest split it can make,
// min(max_depth - 1, 30 code bits + bit_width(n - 1)) + 1. Levels past the tree's own depth
// find no nodes and cost a launch each.
int lbvh_level_limit(int n, int max_depth);

// The launches of one build, by stage, in the order they are queued.
struct LbvhLaunches {
    int bounds = 3;     // prim_bounds, reduce_bounds, morton_codes
    int sort = 0;       // kLbvhSortPasses x kLbvhLaunchesPerSortPass
    int hierarchy = 0;  // lbvh_root, then kLbvhLaunchesPerHierarchyLevel per level but the last
    int summarize = 0;  // summarize_level, one per level, bottom-up
    int place = 0;      // place_level, one per level, top-down
    int emit = 1;       // emit_nodes
    int total() const { return bounds + sort + hierarchy + summarize + place + emit; }
};

// For a build that queues `levels` levels (lbvh_level_limit).
LbvhLaunches lbvh_launches(int levels);

}  // namespace reel
