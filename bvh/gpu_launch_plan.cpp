#include "bvh/gpu_launch_plan.h"

#include <algorithm>
#include <iterator>

namespace reel {
namespace {

PlannedLaunch planned(GpuKernel kernel, std::size_t groups, std::size_t local,
                      BuildStage stage = BuildStage::other, LaunchKind kind = LaunchKind::other) {
    return {kernel, groups, local, stage, kind};
}

}  // namespace

const char* gpu_kernel_name(GpuKernel kernel) {
    // In GpuKernel's order.
    static constexpr const char* kNames[] = {
        "prim_bounds",    "reduce_bounds",   "plan_root",  "bin_large",    "reduce_large",
        "split_large",    "partition_large", "bin_medium", "split_medium", "partition_medium",
        "emit_level",     "emit_count",      "emit_write", "plan_write",   "build_subtrees",
        "place_subtrees", "finalize_leaves"};
    static_assert(std::size(kNames) == kGpuKernelCount);
    return kNames[static_cast<int>(kernel)];
}

int plan_groups_for(int tasks, const GpuLaunchShape& shape) {
    return std::max(1, static_cast<int>(ceil_div(tasks, shape.plan_tasks_per_group)));
}

std::vector<PlannedLaunch> root_launches(const GpuLaunchShape& shape) {
    const std::size_t wg = shape.wg_plan;
    return {planned(GpuKernel::prim_bounds, shape.bounds_groups, wg),
            planned(GpuKernel::reduce_bounds, 1, wg), planned(GpuKernel::plan_root, 1, wg),
            planned(GpuKernel::plan_write, 1, wg)};
}

std::vector<PlannedLaunch> level_launches(const LevelGrid& grid, const GpuLaunchShape& shape) {
    std::vector<PlannedLaunch> plan;
    if (grid.tasks == 0) return plan;
    const std::size_t lm = shape.wg_large_medium, wg = shape.wg_plan;
    if (grid.large_tasks > 0) {
        const BuildStage large = BuildStage::large;
        plan.push_back(
            planned(GpuKernel::bin_large, grid.large_groups, lm, large, LaunchKind::bin));
        plan.push_back(
            planned(GpuKernel::reduce_large, grid.reduce_groups, lm, large, LaunchKind::bin));
        plan.push_back(
            planned(GpuKernel::split_large, grid.large_tasks, lm, large, LaunchKind::split));
        plan.push_back(planned(GpuKernel::partition_large, grid.large_groups, lm, large,
                               LaunchKind::partition));
    }
    if (grid.medium_tasks > 0) {
        const BuildStage medium = BuildStage::medium;
        plan.push_back(
            planned(GpuKernel::bin_medium, grid.medium_groups, lm, medium, LaunchKind::bin));
        // A medium task of one group was split and partitioned by that group
        // (kernels/build/bin_pass.h); only tasks of several groups are left.
        if (grid.medium_spans_groups) {
            plan.push_back(
                planned(GpuKernel::split_medium, grid.medium_tasks, lm, medium, LaunchKind::split));
            plan.push_back(planned(GpuKernel::partition_medium, grid.medium_groups, lm, medium,
                                   LaunchKind::partition));
        }
    }
    const std::size_t groups = plan_groups_for(grid.tasks, shape);
    if (groups == 1) {
        plan.push_back(planned(GpuKernel::emit_level, 1, wg));
    } else {
        plan.push_back(planned(GpuKernel::emit_count, groups, wg));
        plan.push_back(planned(GpuKernel::emit_write, groups, wg));
        plan.push_back(planned(GpuKernel::plan_write, groups, wg));
    }
    return plan;
}

std::vector<PlannedLaunch> final_launches(int subtrees, int level_nodes,
                                          const GpuLaunchShape& shape) {
    std::vector<PlannedLaunch> plan;
    const std::size_t wg = shape.wg_plan;
    if (subtrees > 0) {
        plan.push_back(planned(GpuKernel::build_subtrees, ceil_div(subtrees, shape.wg_small),
                               shape.wg_small, BuildStage::small, LaunchKind::bin));
        plan.push_back(planned(GpuKernel::place_subtrees,
                               ceil_div(subtrees, shape.plan_tasks_per_group), wg,
                               BuildStage::small));
    }
    // The levels' leaves; the subtrees' are final, and their roots are among the levels' nodes.
    plan.push_back(planned(GpuKernel::finalize_leaves, ceil_div(level_nodes, wg), wg));
    return plan;
}

int final_launch_count(int subtrees) {
    return static_cast<int>(final_launches(subtrees, 0, GpuLaunchShape{}).size());
}

}  // namespace reel
