#include "bvh/gpu_build_buffers.h"

#include <algorithm>

#include "bvh/gpu_launch_plan.h"
#include "kernels/shared/bin.h"
#include "kernels/shared/build_types.h"
#include "kernels/shared/bvh_node.h"

namespace reel {

GpuBuildCapacity GpuBuildCapacity::for_triangles(int n, const BuildSettings& settings,
                                                 const GpuLaunchShape& shape) {
    GpuBuildCapacity c;
    c.triangles = std::max(n, 1);
    const int cap = c.triangles;
    // Every task holds more than leaf_size triangles, so a level has at most this many.
    c.tasks = cap / (settings.leaf_size + 1) + 1;
    const int min_tpg = std::min(shape.tris_per_group_large, shape.tris_per_group_medium);
    c.stage_tasks = cap / std::min(settings.small_threshold, cap) + 1;
    c.groups = cap / min_tpg + c.stage_tasks + 1;
    c.reduce_groups = c.groups / shape.reduce_fanin + c.stage_tasks + 1;
    c.plan_groups = plan_groups_for(c.tasks, shape) + 1;
    return c;
}

GpuBuildBuffers::GpuBuildBuffers(ClContext& cl, const GpuBuildCapacity& cap,
                                 const BuildSettings& settings, const GpuLaunchShape& shape)
    : capacity(cap) {
    const std::size_t n = cap.triangles, nodes = cap.nodes(), tasks = cap.tasks;
    const std::size_t bins3 = 3 * std::max(settings.bins, settings.top_bins);

    bounds.partials = cl.buffer(shape.bounds_groups * sizeof(Bounds6));
    bounds.root_box = cl.buffer(sizeof(Aabb));
    bounds.root_centroids = cl.buffer(sizeof(Aabb));
    bounds.first_bad = cl.buffer(sizeof(int));

    for (int p = 0; p < 2; ++p) {
        level.indices[p] = cl.buffer(n * sizeof(int));
        level.boxes[p] = cl.buffer(n * sizeof(Aabb));
        level.tasks[p] = cl.buffer(tasks * sizeof(BuildTask));
        level.counters[p] = cl.buffer(sizeof(LevelCounters));
    }

    bins.partials = cl.buffer(std::size_t(cap.groups) * bins3 * sizeof(Bin));
    bins.partial_ids = cl.buffer(cap.groups * sizeof(IdRange));
    bins.reduced = cl.buffer(std::size_t(cap.reduce_groups) * bins3 * sizeof(Bin));
    bins.reduced_ids = cl.buffer(cap.reduce_groups * sizeof(IdRange));
    bins.bin_of = cl.buffer(n * sizeof(cl_uchar4));
    // Each binning work-item's own counts, which the partition takes its side counts from
    // (kernels/build/binning.h); a group with one shared bin row keeps none.
    const std::size_t wi_count_rows =
        shape.shared_bin_atomics ? 1 : std::size_t(cap.groups) * shape.wg_large_medium;
    bins.wi_counts = cl.buffer(wi_count_rows * bins3 * sizeof(cl_int));

    split.decisions = cl.buffer(tasks * sizeof(SplitDecision));
    split.cursors = cl.buffer(2 * tasks * sizeof(int));
    split.child_centroids = cl.buffer(tasks * sizeof(ChildCentroids));

    plan.stage_tasks = cl.buffer(cap.stage_tasks * sizeof(StageTask));
    plan.groups = cl.buffer(cap.groups * sizeof(GroupMap));
    plan.reduce_map = cl.buffer(cap.reduce_groups * sizeof(GroupMap));
    plan.emit_partials = cl.buffer(cap.plan_groups * sizeof(EmitCounts));
    plan.plan_partials = cl.buffer(cap.plan_groups * sizeof(PlanCounts));

    // A subtree holds more than leaf_size triangles of its own: at most one per task slot.
    small.subtrees = cl.buffer(tasks * sizeof(SubtreeRecord));
    small.subtree_nodes = cl.buffer(tasks * sizeof(int));
    small.scratch_nodes = cl.buffer(nodes * sizeof(BvhNode));

    tree.nodes = cl.buffer(nodes * sizeof(BvhNode));
    tree.node_aux = cl.buffer(nodes * sizeof(int));
    tree.out_indices = cl.buffer(n * sizeof(int));
    tree.totals = cl.buffer(sizeof(BuildTotals));
}

}  // namespace reel
