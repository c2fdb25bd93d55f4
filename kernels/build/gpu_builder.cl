/* The device SAH BVH builder of Sopin, Bogolepov and Ulyanov (GraphiCon 2011), as one
 * program: its kernels, in launch order, each a thin entry point into the stage header that
 * holds its work (bvh/README.md draws the stages). The host binds every argument through
 * bvh/gpu_build_kernels.cpp, in the order written here.
 *
 * Compile-time switches, set by bvh/gpu_builder.cpp from BuildSettings and the device's
 * launch shape (bvh/gpu_launch_shape.h):
 *   REEL_BINS_MAX       the larger of bins and top_bins: sizes every bin array
 *   REEL_SUBTREE_BINS   bins per axis a small-stage node may use
 *   REEL_WG_LM          work-group size of the large and medium stages
 *   REEL_WG_SMALL       work-group size of the small stage
 *   REEL_WG_PLAN        work-group size of bounds, planning, placement and leaf output
 *   REEL_TPG_LARGE      triangles per binning group, large stage
 *   REEL_TPG_MEDIUM     triangles per binning group, medium stage
 *   REEL_REDUCE_FANIN   partials one group of the large stage's reduction folds
 *   REEL_PLAN_TASKS     tasks per planning group
 *   REEL_STRIDED_LOOPS  (GPUs) work-items stride over a share instead of taking a chunk
 *   REEL_BIN_SHARED_ATOMICS (GPUs) one row of bins per group, with local atomics */
#if !defined(REEL_BINS_MAX) || !defined(REEL_WG_LM) || !defined(REEL_WG_SMALL) ||      \
    !defined(REEL_WG_PLAN) || !defined(REEL_TPG_LARGE) || !defined(REEL_TPG_MEDIUM) || \
    !defined(REEL_REDUCE_FANIN) || !defined(REEL_PLAN_TASKS)
#error "gpu_builder.cl needs the launch shape's -D switches (GpuLaunchShape::defines)"
#endif

#include "bin_pass.h"
#include "bounds.h"
#include "finalize.h"
#include "partition.h"
#include "plan.h"
#include "reduce.h"
#include "small_stage.h"
#include "split.h"

#define REEL_GROUP_SIZE(n) __attribute__((reqd_work_group_size(n, 1, 1)))

/* Step 0: per-triangle boxes and ids, the first non-finite triangle (bounds.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void prim_bounds(__global const Triangle* triangles,
                                                        const int n, const int per_group,
                                                        __global Aabb* boxes, __global int* indices,
                                                        __global Bounds6* partials,
                                                        __global int* first_bad) {
    __local Bounds6 scratch[REEL_WG_PLAN];
    prim_bounds_group(triangles, n, per_group, boxes, indices, partials, first_bad, scratch);
}

__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void reduce_bounds(__global const Bounds6* partials,
                                                          const int count, __global Aabb* root_box,
                                                          __global Aabb* root_centroids) {
    __local Bounds6 scratch[REEL_WG_PLAN];
    reduce_bounds_group(partials, count, root_box, root_centroids, scratch);
}

/* The root as level 0's one task, or the build's one subtree (plan.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void plan_root(
    __global BuildTask* tasks, __global const Aabb* root_centroids, __global const int* first_bad,
    const int n, const BuildParams params, __global EmitCounts* emit_partials,
    __global PlanCounts* plan_partials, __global SubtreeRecord* subtrees,
    __global LevelCounters* before_root) {
    if (get_local_id(0) == 0)
        plan_root_item(tasks, root_centroids, first_bad, n, params, emit_partials, plan_partials,
                       subtrees, before_root);
}

/* Per level: binning of the large and medium stages (bin_pass.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LM) void bin_large(
    __global const LevelCounters* level, __global const GroupMap* groups,
    __global const StageTask* stage_tasks, __global const BuildTask* tasks,
    __global const Aabb* boxes, __global const int* indices, __global Bin* partials,
    __global IdRange* partial_ids, __global uchar4* bin_of, __global int* wi_counts,
    const BuildParams params, __global BvhNode* nodes, __global SplitDecision* decisions,
    __global int* cursors, __global ChildCentroids* child_centroids, __global int* indices_out,
    __global Aabb* boxes_out) {
    __local BinPassLocals locals;
    bin_group(level, groups, stage_tasks, tasks, boxes, indices, partials, partial_ids, bin_of,
              wi_counts, params, nodes, decisions, cursors, child_centroids, indices_out, boxes_out,
              &locals, 0);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LM) void bin_medium(
    __global const LevelCounters* level, __global const GroupMap* groups,
    __global const StageTask* stage_tasks, __global const BuildTask* tasks,
    __global const Aabb* boxes, __global const int* indices, __global Bin* partials,
    __global IdRange* partial_ids, __global uchar4* bin_of, __global int* wi_counts,
    const BuildParams params, __global BvhNode* nodes, __global SplitDecision* decisions,
    __global int* cursors, __global ChildCentroids* child_centroids, __global int* indices_out,
    __global Aabb* boxes_out) {
    __local BinPassLocals locals;
    bin_group(level, groups, stage_tasks, tasks, boxes, indices, partials, partial_ids, bin_of,
              wi_counts, params, nodes, decisions, cursors, child_centroids, indices_out, boxes_out,
              &locals, 1);
}

/* The large stage's cross-group reduction (reduce.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LM) void reduce_large(
    __global const LevelCounters* level, __global const GroupMap* reduce_map,
    __global const Bin* partials, __global const IdRange* partial_ids, __global Bin* reduced,
    __global IdRange* reduced_ids, __global const StageTask* stage_tasks,
    __global const BuildTask* tasks, const BuildParams params) {
    reduce_large_group(level, reduce_map, partials, partial_ids, reduced, reduced_ids, stage_tasks,
                       tasks, params);
}

/* The split search, one group per node (split.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LM) void split_large(
    __global const LevelCounters* level, __global const StageTask* stage_tasks,
    __global const BuildTask* tasks, __global const Bin* group_partials,
    __global const IdRange* group_ids, __global const Bin* reduced,
    __global const IdRange* reduced_ids, const BuildParams params, __global BvhNode* nodes,
    __global SplitDecision* decisions, __global int* cursors,
    __global ChildCentroids* child_centroids) {
    __local Bin merged[REEL_BINS3];
    split_group(level, stage_tasks, tasks, group_partials, group_ids, reduced, reduced_ids, params,
                nodes, decisions, cursors, child_centroids, merged, 0);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LM) void split_medium(
    __global const LevelCounters* level, __global const StageTask* stage_tasks,
    __global const BuildTask* tasks, __global const Bin* group_partials,
    __global const IdRange* group_ids, __global const Bin* reduced,
    __global const IdRange* reduced_ids, const BuildParams params, __global BvhNode* nodes,
    __global SplitDecision* decisions, __global int* cursors,
    __global ChildCentroids* child_centroids) {
    __local Bin merged[REEL_BINS3];
    split_group(level, stage_tasks, tasks, group_partials, group_ids, reduced, reduced_ids, params,
                nodes, decisions, cursors, child_centroids, merged, 1);
}

/* The scatter into the next level's buffers (partition.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LM) void partition_large(
    __global const LevelCounters* level, __global const GroupMap* groups,
    __global const StageTask* stage_tasks, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const uchar4* bin_of,
    __global const int* indices_in, __global int* indices_out, __global const Aabb* boxes_in,
    __global Aabb* boxes_out, __global const int* wi_counts, __global int* cursors,
    __global ChildCentroids* child_centroids, const BuildParams params) {
    __local PartitionLocals locals;
    partition_group(level, groups, stage_tasks, tasks, decisions, bin_of, indices_in, indices_out,
                    boxes_in, boxes_out, wi_counts, cursors, child_centroids, params, &locals, 0);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LM) void partition_medium(
    __global const LevelCounters* level, __global const GroupMap* groups,
    __global const StageTask* stage_tasks, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const uchar4* bin_of,
    __global const int* indices_in, __global int* indices_out, __global const Aabb* boxes_in,
    __global Aabb* boxes_out, __global const int* wi_counts, __global int* cursors,
    __global ChildCentroids* child_centroids, const BuildParams params) {
    __local PartitionLocals locals;
    partition_group(level, groups, stage_tasks, tasks, decisions, bin_of, indices_in, indices_out,
                    boxes_in, boxes_out, wi_counts, cursors, child_centroids, params, &locals, 1);
}

/* Emission and planning of the next level (plan.h): emit_level for a level of one plan
 * group, else emit_count, emit_write and plan_write. */
__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void emit_level(
    __global const LevelCounters* level, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const int* cursors, const BuildParams params,
    const int node_capacity, const int task_capacity,
    __global const ChildCentroids* child_centroids, __global SubtreeRecord* subtrees,
    const int parity_in, __global BvhNode* nodes, __global int* node_aux,
    __global BuildTask* next_tasks, __global StageTask* stage_tasks, __global GroupMap* groups,
    __global GroupMap* reduce_map, const int group_capacity, __global BuildTotals* totals,
    __global LevelCounters* next) {
    __local int8 buf[REEL_WG_PLAN];
    __local PlanScratch scratch;
    emit_level_group(level, tasks, decisions, cursors, params, node_capacity, task_capacity,
                     child_centroids, subtrees, parity_in, nodes, node_aux, next_tasks, stage_tasks,
                     groups, reduce_map, group_capacity, totals, next, buf, &scratch);
}

__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void emit_count(__global const LevelCounters* level,
                                                       __global const BuildTask* tasks,
                                                       __global const SplitDecision* decisions,
                                                       __global const int* cursors,
                                                       const BuildParams params,
                                                       __global EmitCounts* emit_partials) {
    __local int8 buf[REEL_WG_PLAN];
    emit_count_group(level, tasks, decisions, cursors, params, emit_partials, buf);
}

__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void emit_write(
    __global const LevelCounters* level, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const int* cursors, const BuildParams params,
    const int node_capacity, const int task_capacity, __global const EmitCounts* emit_partials,
    __global PlanCounts* plan_partials, __global const ChildCentroids* child_centroids,
    __global SubtreeRecord* subtrees, const int parity_in, __global BvhNode* nodes,
    __global int* node_aux, __global BuildTask* next_tasks, __global BuildTotals* totals) {
    __local int8 buf[REEL_WG_PLAN];
    emit_write_group(level, tasks, decisions, cursors, params, node_capacity, task_capacity,
                     emit_partials, plan_partials, child_centroids, subtrees, parity_in, nodes,
                     node_aux, next_tasks, totals, buf);
}

__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void plan_write(
    __global const LevelCounters* level, const int node_capacity, const int task_capacity,
    __global const BuildTask* tasks, __global const EmitCounts* emit_partials,
    __global const PlanCounts* plan_partials, const BuildParams params,
    __global StageTask* stage_tasks, __global GroupMap* groups, __global GroupMap* reduce_map,
    const int group_capacity, __global LevelCounters* next) {
    __local int8 buf[REEL_WG_PLAN];
    __local PlanScratch scratch;
    plan_write_group(level, node_capacity, task_capacity, tasks, emit_partials, plan_partials,
                     params, stage_tasks, groups, reduce_map, group_capacity, next, buf, &scratch);
}

/* After the last level: every subtree at once, then placed (small_stage.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_SMALL) void build_subtrees(
    const int count, __global const SubtreeRecord* subtrees, const BuildParams params,
    __global Aabb* boxes0, __global Aabb* boxes1, __global int* indices0, __global int* indices1,
    __global uchar4* bin_of, __global BvhNode* scratch_nodes, __global int* out_indices,
    __global int* subtree_nodes, __global BuildTotals* totals) {
    __local Bin bins[REEL_WG_SMALL * 3 * REEL_SUBTREE_BINS];
    const int i = (int)get_global_id(0);
    if (i >= count) return; /* no barrier follows */
    build_subtree_item(i, subtrees, params, boxes0, boxes1, indices0, indices1, bin_of,
                       scratch_nodes, out_indices, subtree_nodes, totals,
                       bins + (int)get_local_id(0) * 3 * REEL_SUBTREE_BINS);
}

__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void place_subtrees(
    const int count, const int level_nodes, __global const SubtreeRecord* subtrees,
    __global const int* subtree_nodes, __global const BvhNode* scratch_nodes,
    __global BvhNode* nodes, __global int* node_aux, __global BuildTotals* totals) {
    __local int2 buf[REEL_WG_PLAN];
    place_subtrees_group(count, level_nodes, subtrees, subtree_nodes, scratch_nodes, nodes,
                         node_aux, totals, buf);
}

/* Every leaf's ids out of the ping-pong buffers, sorted (finalize.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_PLAN) void finalize_leaves(
    const int node_count, __global BvhNode* nodes, __global const int* node_aux,
    __global const int* indices0, __global const int* indices1, __global const Aabb* boxes0,
    __global const Aabb* boxes1, __global int* out) {
    const int i = (int)get_global_id(0);
    if (i < node_count) finalize_leaf(i, nodes, node_aux, indices0, indices1, boxes0, boxes1, out);
}
