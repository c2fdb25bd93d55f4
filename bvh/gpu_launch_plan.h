#pragma once
// Which kernels of kernels/build/gpu_builder.cl one build launches, with how many work-groups
// of what size, stage by stage: the one description that the device builder launches from and
// that reel bench's GPU time model counts (renderer/bench/gpu_time_model.cpp), so the two
// cannot drift apart.

#include <cstddef>
#include <vector>

#include "bvh/ceil_div.h"
#include "bvh/gpu_launch_shape.h"
#include "bvh/level_grid.h"

namespace reel {

// The kernels of the builder program, in the order a level launches them.
enum class GpuKernel {
    prim_bounds,
    reduce_bounds,
    plan_root,
    bin_large,
    reduce_large,
    split_large,
    partition_large,
    bin_medium,
    split_medium,
    partition_medium,
    emit_level,
    emit_count,
    emit_write,
    plan_write,
    build_subtrees,
    place_subtrees,
    finalize_leaves,
};
inline constexpr int kGpuKernelCount = static_cast<int>(GpuKernel::finalize_leaves) + 1;

// The kernel's name in the program.
const char* gpu_kernel_name(GpuKernel kernel);

// What a launch's device time is counted under in BuildTimings.
enum class BuildStage { large, medium, small, other };
enum class LaunchKind { bin, split, partition, other };

struct PlannedLaunch {
    GpuKernel kernel;
    std::size_t groups = 0;
    std::size_t local = 0;  // work-items per group
    BuildStage stage = BuildStage::other;
    LaunchKind kind = LaunchKind::other;
};

// Before the first level: the triangles' bounds (prim_bounds over shape.bounds_groups, then
// reduce_bounds), and the root planned as the one child of a level before it (plan_root, then
// plan_write of one group).
std::vector<PlannedLaunch> root_launches(const GpuLaunchShape& shape);

// One level sized for `grid`: bin, reduce, split and partition of the large stage; bin of the
// medium stage, with its split and partition only when a medium task spans groups; then the
// emission and planning, one launch (emit_level) for a level of one plan group, else
// emit_count, emit_write and plan_write. A level without tasks launches nothing.
std::vector<PlannedLaunch> level_launches(const LevelGrid& grid, const GpuLaunchShape& shape);

// After the last level, whose planning counted `subtrees` records and `level_nodes` nodes:
// build_subtrees and place_subtrees when there are subtrees, then finalize_leaves.
std::vector<PlannedLaunch> final_launches(int subtrees, int level_nodes,
                                          const GpuLaunchShape& shape);
// How many launches final_launches() makes: `subtrees` decides it, the node count only sizes
// finalize_leaves.
int final_launch_count(int subtrees);

// Plan groups of a level of `tasks` tasks (at least one).
int plan_groups_for(int tasks, const GpuLaunchShape& shape);

}  // namespace reel
