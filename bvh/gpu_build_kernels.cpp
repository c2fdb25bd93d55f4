#include "bvh/gpu_build_kernels.h"

#include <string>

#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"

namespace reel {
namespace {

constexpr const char* kProgram = "build/gpu_builder.cl";

}  // namespace

GpuBuildKernels::GpuBuildKernels(ClContext& cl, const std::string& defines) : cl_(cl) {
    for (int k = 0; k < kGpuKernelCount; ++k)
        kernels_[k] = cl_.kernel(kProgram, gpu_kernel_name(static_cast<GpuKernel>(k)), defines);
}

void GpuBuildKernels::bind(const PlannedLaunch& launch, const BindContext& c) {
    const GpuBuildBuffers& b = c.buffers;
    const LevelView& lv = c.level;
    switch (launch.kernel) {
        case GpuKernel::prim_bounds:
            return bind_prim_bounds(
                *c.triangles, c.triangle_count,
                static_cast<int>(ceil_div(c.triangle_count, c.shape.bounds_groups)), b);
        case GpuKernel::reduce_bounds:
            return bind_reduce_bounds(c.shape.bounds_groups, b);
        case GpuKernel::plan_root:
            return bind_plan_root(c.triangle_count, c.params, b);
        case GpuKernel::bin_large:
        case GpuKernel::bin_medium:
            return bind_bin(launch.kernel, lv, c.params, b);
        case GpuKernel::reduce_large:
            return bind_reduce_large(lv, c.params, b);
        case GpuKernel::split_large:
        case GpuKernel::split_medium:
            return bind_split(launch.kernel, lv, c.params, b);
        case GpuKernel::partition_large:
        case GpuKernel::partition_medium:
            return bind_partition(launch.kernel, lv, c.params, b);
        case GpuKernel::emit_level:
            return bind_emit_level(lv, c.params, b);
        case GpuKernel::emit_count:
            return bind_emit_count(lv, c.params, b);
        case GpuKernel::emit_write:
            return bind_emit_write(lv, c.params, b);
        case GpuKernel::plan_write:
            // For the root: level 1's counts (plan_root wrote them) into level 0's.
            return bind_plan_write(lv.counts, lv.next_counts, lv.next_tasks, c.params, b);
        case GpuKernel::build_subtrees:
            return bind_build_subtrees(c.subtrees, c.params, b);
        case GpuKernel::place_subtrees:
            return bind_place_subtrees(c.subtrees, c.level_nodes, b);
        case GpuKernel::finalize_leaves:
            return bind_finalize_leaves(c.level_nodes, b);
    }
    throw InternalError("gpu builder: no binding for kernel " +
                        std::to_string(static_cast<int>(launch.kernel)));
}

void GpuBuildKernels::bind_prim_bounds(const cl::Buffer& triangles, int n, int per_group,
                                       const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::prim_bounds], global<const Triangle>(triangles), n,
                     per_group, global<Aabb>(b.level.boxes[0]), global<int>(b.level.indices[0]),
                     global<Bounds6>(b.bounds.partials), global<int>(b.bounds.first_bad));
}

void GpuBuildKernels::bind_reduce_bounds(int groups, const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::reduce_bounds],
                     global<const Bounds6>(b.bounds.partials), groups,
                     global<Aabb>(b.bounds.root_box), global<Aabb>(b.bounds.root_centroids));
}

void GpuBuildKernels::bind_plan_root(int n, const BuildParams& params, const GpuBuildBuffers& b) {
    bind_kernel_args(
        cl_, (*this)[GpuKernel::plan_root], global<BuildTask>(b.level.tasks[0]),
        global<const Aabb>(b.bounds.root_centroids), global<const int>(b.bounds.first_bad), n,
        params, global<EmitCounts>(b.plan.emit_partials), global<PlanCounts>(b.plan.plan_partials),
        global<SubtreeRecord>(b.small.subtrees), global<LevelCounters>(b.level.counters[1]));
}

void GpuBuildKernels::bind_bin(GpuKernel k, const LevelView& lv, const BuildParams& params,
                               const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[k], global<const LevelCounters>(lv.counts),
                     global<const GroupMap>(b.plan.groups),
                     global<const StageTask>(b.plan.stage_tasks), global<const BuildTask>(lv.tasks),
                     global<const Aabb>(lv.boxes_in), global<const int>(lv.indices_in),
                     global<Bin>(b.bins.partials), global<IdRange>(b.bins.partial_ids),
                     global<cl_uchar4>(b.bins.bin_of), global<int>(b.bins.wi_counts), params,
                     global<BvhNode>(b.tree.nodes), global<SplitDecision>(b.split.decisions),
                     global<int>(b.split.cursors), global<ChildCentroids>(b.split.child_centroids),
                     global<int>(lv.indices_out), global<Aabb>(lv.boxes_out));
}

void GpuBuildKernels::bind_reduce_large(const LevelView& lv, const BuildParams& params,
                                        const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::reduce_large], global<const LevelCounters>(lv.counts),
                     global<const GroupMap>(b.plan.reduce_map), global<const Bin>(b.bins.partials),
                     global<const IdRange>(b.bins.partial_ids), global<Bin>(b.bins.reduced),
                     global<IdRange>(b.bins.reduced_ids),
                     global<const StageTask>(b.plan.stage_tasks), global<const BuildTask>(lv.tasks),
                     params);
}

void GpuBuildKernels::bind_split(GpuKernel k, const LevelView& lv, const BuildParams& params,
                                 const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[k], global<const LevelCounters>(lv.counts),
                     global<const StageTask>(b.plan.stage_tasks), global<const BuildTask>(lv.tasks),
                     global<const Bin>(b.bins.partials), global<const IdRange>(b.bins.partial_ids),
                     global<const Bin>(b.bins.reduced), global<const IdRange>(b.bins.reduced_ids),
                     params, global<BvhNode>(b.tree.nodes),
                     global<SplitDecision>(b.split.decisions), global<int>(b.split.cursors),
                     global<ChildCentroids>(b.split.child_centroids));
}

void GpuBuildKernels::bind_partition(GpuKernel k, const LevelView& lv, const BuildParams& params,
                                     const GpuBuildBuffers& b) {
    bind_kernel_args(
        cl_, (*this)[k], global<const LevelCounters>(lv.counts),
        global<const GroupMap>(b.plan.groups), global<const StageTask>(b.plan.stage_tasks),
        global<const BuildTask>(lv.tasks), global<const SplitDecision>(b.split.decisions),
        global<const cl_uchar4>(b.bins.bin_of), global<const int>(lv.indices_in),
        global<int>(lv.indices_out), global<const Aabb>(lv.boxes_in), global<Aabb>(lv.boxes_out),
        global<const int>(b.bins.wi_counts), global<int>(b.split.cursors),
        global<ChildCentroids>(b.split.child_centroids), params);
}

void GpuBuildKernels::bind_emit_level(const LevelView& lv, const BuildParams& params,
                                      const GpuBuildBuffers& b) {
    const GpuBuildCapacity& cap = b.capacity;
    bind_kernel_args(
        cl_, (*this)[GpuKernel::emit_level], global<const LevelCounters>(lv.counts),
        global<const BuildTask>(lv.tasks), global<const SplitDecision>(b.split.decisions),
        global<const int>(b.split.cursors), params, cap.nodes(), cap.tasks,
        global<const ChildCentroids>(b.split.child_centroids),
        global<SubtreeRecord>(b.small.subtrees), lv.parity, global<BvhNode>(b.tree.nodes),
        global<int>(b.tree.node_aux), global<BuildTask>(lv.next_tasks),
        global<StageTask>(b.plan.stage_tasks), global<GroupMap>(b.plan.groups),
        global<GroupMap>(b.plan.reduce_map), cap.groups, global<BuildTotals>(b.tree.totals),
        global<LevelCounters>(lv.next_counts));
}

void GpuBuildKernels::bind_emit_count(const LevelView& lv, const BuildParams& params,
                                      const GpuBuildBuffers& b) {
    bind_kernel_args(
        cl_, (*this)[GpuKernel::emit_count], global<const LevelCounters>(lv.counts),
        global<const BuildTask>(lv.tasks), global<const SplitDecision>(b.split.decisions),
        global<const int>(b.split.cursors), params, global<EmitCounts>(b.plan.emit_partials));
}

void GpuBuildKernels::bind_emit_write(const LevelView& lv, const BuildParams& params,
                                      const GpuBuildBuffers& b) {
    const GpuBuildCapacity& cap = b.capacity;
    bind_kernel_args(
        cl_, (*this)[GpuKernel::emit_write], global<const LevelCounters>(lv.counts),
        global<const BuildTask>(lv.tasks), global<const SplitDecision>(b.split.decisions),
        global<const int>(b.split.cursors), params, cap.nodes(), cap.tasks,
        global<const EmitCounts>(b.plan.emit_partials), global<PlanCounts>(b.plan.plan_partials),
        global<const ChildCentroids>(b.split.child_centroids),
        global<SubtreeRecord>(b.small.subtrees), lv.parity, global<BvhNode>(b.tree.nodes),
        global<int>(b.tree.node_aux), global<BuildTask>(lv.next_tasks),
        global<BuildTotals>(b.tree.totals));
}

void GpuBuildKernels::bind_plan_write(const cl::Buffer& counts, const cl::Buffer& next_counts,
                                      const cl::Buffer& next_tasks, const BuildParams& params,
                                      const GpuBuildBuffers& b) {
    const GpuBuildCapacity& cap = b.capacity;
    bind_kernel_args(cl_, (*this)[GpuKernel::plan_write], global<const LevelCounters>(counts),
                     cap.nodes(), cap.tasks, global<const BuildTask>(next_tasks),
                     global<const EmitCounts>(b.plan.emit_partials),
                     global<const PlanCounts>(b.plan.plan_partials), params,
                     global<StageTask>(b.plan.stage_tasks), global<GroupMap>(b.plan.groups),
                     global<GroupMap>(b.plan.reduce_map), cap.groups,
                     global<LevelCounters>(next_counts));
}

void GpuBuildKernels::bind_build_subtrees(int subtrees, const BuildParams& params,
                                          const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::build_subtrees], subtrees,
                     global<const SubtreeRecord>(b.small.subtrees), params,
                     global<Aabb>(b.level.boxes[0]), global<Aabb>(b.level.boxes[1]),
                     global<int>(b.level.indices[0]), global<int>(b.level.indices[1]),
                     global<cl_uchar4>(b.bins.bin_of), global<BvhNode>(b.small.scratch_nodes),
                     global<int>(b.tree.out_indices), global<int>(b.small.subtree_nodes),
                     global<BuildTotals>(b.tree.totals));
}

void GpuBuildKernels::bind_place_subtrees(int subtrees, int level_nodes, const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::place_subtrees], subtrees, level_nodes,
                     global<const SubtreeRecord>(b.small.subtrees),
                     global<const int>(b.small.subtree_nodes),
                     global<const BvhNode>(b.small.scratch_nodes), global<BvhNode>(b.tree.nodes),
                     global<int>(b.tree.node_aux), global<BuildTotals>(b.tree.totals));
}

void GpuBuildKernels::bind_finalize_leaves(int level_nodes, const GpuBuildBuffers& b) {
    bind_kernel_args(cl_, (*this)[GpuKernel::finalize_leaves], level_nodes,
                     global<BvhNode>(b.tree.nodes), global<const int>(b.tree.node_aux),
                     global<const int>(b.level.indices[0]), global<const int>(b.level.indices[1]),
                     global<const Aabb>(b.level.boxes[0]), global<const Aabb>(b.level.boxes[1]),
                     global<int>(b.tree.out_indices));
}

}  // namespace reel
