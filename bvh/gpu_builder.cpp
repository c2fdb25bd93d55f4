#include "bvh/gpu_builder.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>

#include "kernels/shared/bin.h"
#include "kernels/shared/build_types.h"

namespace reel {
namespace {

// The device's launch shape, with overlap_levels as REEL_OVERLAP_LEVELS says if it is set.
GpuLaunchShape shape_for(const ClContext& cl, const BuildSettings& settings) {
    GpuLaunchShape shape = GpuLaunchShape::for_device(cl.device_description(),
                                                      std::max(settings.bins, settings.top_bins),
                                                      settings.subtree_bins_max());
    if (const std::optional<bool> overlap =
            overlap_levels_override(std::getenv("REEL_OVERLAP_LEVELS")))
        shape.overlap_levels = *overlap;
    return shape;
}

constexpr const char* kProgram = "build/gpu_builder.cl";
constexpr const char* kStatsProgram = "build/tree_stats.cl";

int ceil_div(int a, int b) { return (a + b - 1) / b; }

}  // namespace

GpuBuilder::GpuBuilder(ClContext& cl, const BuildSettings& settings)
    : GpuBuilder(cl, settings, shape_for(cl, settings)) {}

GpuBuilder::GpuBuilder(ClContext& cl, const BuildSettings& settings, const GpuLaunchShape& shape)
    : cl_(cl), settings_(settings), shape_(shape) {
    settings_.validate();
    // The small stage's rows are sized by what its nodes use, not by top_bins.
    const std::string defines =
        shape_.defines(std::max(settings_.bins, settings_.top_bins)) +
        " -D REEL_SUBTREE_BINS=" + std::to_string(settings_.subtree_bins_max());
    auto k = [&](const char* name) { return cl_.kernel(kProgram, name, defines); };
    prim_bounds_ = k("prim_bounds");
    reduce_bounds_ = k("reduce_bounds");
    plan_root_ = k("plan_root");
    emit_count_ = k("emit_count");
    emit_write_ = k("emit_write");
    plan_write_ = k("plan_write");
    emit_level_ = k("emit_level");
    bin_large_ = k("bin_large");
    bin_medium_ = k("bin_medium");
    reduce_large_ = k("reduce_large");
    split_large_ = k("split_large");
    split_medium_ = k("split_medium");
    partition_large_ = k("partition_large");
    partition_medium_ = k("partition_medium");
    build_subtrees_ = k("build_subtrees");
    place_subtrees_ = k("place_subtrees");
    finalize_leaves_ = k("finalize_leaves");
    if (cl_.device_description().fp64) {
        tree_stats_ = cl_.kernel(kStatsProgram, "tree_stats", shape_.tree_stats_defines());
        sah_partials_ = cl_.buffer(shape_.bounds_groups * sizeof(double));
        count_partials_ = cl_.buffer(shape_.bounds_groups * sizeof(cl_int4));
    }
}

void GpuBuilder::reserve(int n) {
    if (n <= capacity_) return;
    const int cap = std::max(n, 1);
    // Every task holds more than leaf_size triangles, so a level has at most this many.
    task_capacity_ = cap / (settings_.leaf_size + 1) + 1;
    const int min_tpg = std::min(shape_.tris_per_group_large, shape_.tris_per_group_medium);
    const int stage_capacity = cap / std::min(settings_.small_threshold, cap) + 1;
    group_capacity_ = cap / min_tpg + stage_capacity + 1;
    const int reduce_capacity = group_capacity_ / shape_.reduce_fanin + stage_capacity + 1;
    const int bins3 = 3 * std::max(settings_.bins, settings_.top_bins);
    const std::size_t node_capacity = 2 * static_cast<std::size_t>(cap);

    bounds_partials_ = cl_.buffer(shape_.bounds_groups * sizeof(Bounds6));
    root_box_ = cl_.buffer(sizeof(Aabb));
    root_centroids_ = cl_.buffer(sizeof(Aabb));
    for (int i = 0; i < 2; ++i) {
        indices_[i] = cl_.buffer(cap * sizeof(int));
        boxes_[i] = cl_.buffer(cap * sizeof(Aabb));
        tasks_[i] = cl_.buffer(task_capacity_ * sizeof(BuildTask));
    }
    out_indices_ = cl_.buffer(cap * sizeof(int));
    // Each binning work-item's own counts, which the partition takes its side counts from
    // (kernels/build/binning.h); a group with one shared bin row keeps none.
    const std::size_t wi_count_rows =
        shape_.shared_bin_atomics ? 1 : std::size_t(group_capacity_) * shape_.wg_large_medium;
    wi_counts_ = cl_.buffer(wi_count_rows * bins3 * sizeof(cl_int));
    bin_of_ = cl_.buffer(cap * sizeof(cl_uchar4));
    nodes_ = cl_.buffer(node_capacity * sizeof(BvhNode));
    node_aux_ = cl_.buffer(node_capacity * sizeof(int));
    decisions_ = cl_.buffer(task_capacity_ * sizeof(SplitDecision));
    cursors_ = cl_.buffer(2 * task_capacity_ * sizeof(int));
    child_centroids_ = cl_.buffer(task_capacity_ * sizeof(ChildCentroids));
    stage_tasks_ = cl_.buffer(stage_capacity * sizeof(StageTask));
    groups_ = cl_.buffer(group_capacity_ * sizeof(GroupMap));
    reduce_map_ = cl_.buffer(reduce_capacity * sizeof(GroupMap));
    const int plan_groups = ceil_div(task_capacity_, shape_.plan_tasks_per_group) + 1;
    emit_partials_ = cl_.buffer(plan_groups * sizeof(EmitCounts));
    plan_partials_ = cl_.buffer(plan_groups * sizeof(PlanCounts));
    // A subtree holds more than leaf_size triangles of its own: at most task_capacity_.
    subtree_nodes_ = cl_.buffer(task_capacity_ * sizeof(int));
    subtrees_ = cl_.buffer(task_capacity_ * sizeof(SubtreeRecord));
    scratch_nodes_ = cl_.buffer(node_capacity * sizeof(BvhNode));
    partials_ = cl_.buffer(std::size_t(group_capacity_) * bins3 * sizeof(Bin));
    partial_ids_ = cl_.buffer(group_capacity_ * sizeof(IdRange));
    reduced_ = cl_.buffer(std::size_t(reduce_capacity) * bins3 * sizeof(Bin));
    reduced_ids_ = cl_.buffer(reduce_capacity * sizeof(IdRange));
    for (cl::Buffer& c : counters_) c = cl_.buffer(sizeof(LevelCounters));
    totals_ = cl_.buffer(sizeof(BuildTotals));
    first_bad_ = cl_.buffer(sizeof(int));
    capacity_ = cap;
}

void GpuBuilder::launch(cl::Kernel& kernel, std::size_t groups, std::size_t local, Stage stage,
                        Kind kind) {
    launches_.push_back({launch_kernel(cl_.queue(), kernel, groups * local, local), stage, kind});
}

void GpuBuilder::launch_plan_write(int plan_groups, const cl::Buffer& level, const cl::Buffer& next,
                                   const cl::Buffer& next_tasks, const BuildParams& params) {
    set_kernel_args(plan_write_, level, 2 * capacity_, task_capacity_, next_tasks, emit_partials_,
                    plan_partials_, params, stage_tasks_, groups_, reduce_map_, group_capacity_,
                    next);
    launch(plan_write_, plan_groups, shape_.wg_plan, Stage::other, Kind::other);
}

cl::Event GpuBuilder::read_counters(int level) {
    // On the readback queue, behind the last launch so far (the planning that wrote these
    // counts), so that launches queued after it do not wait for the read: with overlap_levels
    // the next level's are, and PoCL took 15-50 us to pass a read between two kernels.
    const std::vector<cl::Event> planned{launches_.back().event};
    check_cl(cl_.queue().flush(), "clFlush(gpu build)");  // the read waits for its commands
    cl::Event done;
    auto& q = cl_.readback_queue();
    check_cl(q.enqueueReadBuffer(counters_[level & 1], CL_FALSE, 0, sizeof(LevelCounters),
                                 &counts_read_[level & 1], &planned, &done),
             "clEnqueueReadBuffer(level counters)");
    check_cl(q.flush(), "clFlush(level counters)");
    return done;
}

void GpuBuilder::finish_queues() {
    check_cl(cl_.queue().finish(), "clFinish(gpu build)");
    check_cl(cl_.readback_queue().finish(), "clFinish(level counters)");
}

void GpuBuilder::check_status(const LevelCounters& c, int level) {
    if (c.status == REEL_STATUS_OK) return;
    // Launches sized for the levels below are queued; an empty level makes them no-ops, but
    // they must be done with the buffers before the builder is used again.
    finish_queues();
    const char* what = c.status == REEL_STATUS_TASK_OVERFLOW    ? "task queue overflow"
                       : c.status == REEL_STATUS_GROUP_OVERFLOW ? "group map overflow"
                       : c.status == REEL_STATUS_NODE_OVERFLOW  ? "node array overflow"
                                                                : "unknown status";
    throw InternalError("gpu builder: " + std::string(what) + " at level " + std::to_string(level));
}

void GpuBuilder::launch_level(int level, const LevelGrid& grid, const BuildParams& params) {
    const int p = level & 1;
    const cl::Buffer &in = indices_[p], &out = indices_[1 - p];
    const cl::Buffer &boxes_in = boxes_[p], &boxes_out = boxes_[1 - p];
    const cl::Buffer &tasks = tasks_[p], &counts = counters_[p], &next = counters_[1 - p];
    if (grid.large_tasks > 0) {
        set_kernel_args(bin_large_, counts, groups_, stage_tasks_, tasks, boxes_in, in, partials_,
                        partial_ids_, bin_of_, wi_counts_, params, nodes_, decisions_, cursors_,
                        child_centroids_, out, boxes_out);
        launch(bin_large_, grid.large_groups, shape_.wg_large_medium, Stage::large, Kind::bin);
        set_kernel_args(reduce_large_, counts, reduce_map_, partials_, partial_ids_, reduced_,
                        reduced_ids_, stage_tasks_, tasks, params);
        launch(reduce_large_, grid.reduce_groups, shape_.wg_large_medium, Stage::large, Kind::bin);
        set_kernel_args(split_large_, counts, stage_tasks_, tasks, partials_, partial_ids_,
                        reduced_, reduced_ids_, params, nodes_, decisions_, cursors_,
                        child_centroids_);
        launch(split_large_, grid.large_tasks, shape_.wg_large_medium, Stage::large, Kind::split);
        set_kernel_args(partition_large_, counts, groups_, stage_tasks_, tasks, decisions_, bin_of_,
                        in, out, boxes_in, boxes_out, wi_counts_, cursors_, child_centroids_,
                        params);
        launch(partition_large_, grid.large_groups, shape_.wg_large_medium, Stage::large,
               Kind::partition);
    }
    if (grid.medium_tasks > 0) {
        set_kernel_args(bin_medium_, counts, groups_, stage_tasks_, tasks, boxes_in, in, partials_,
                        partial_ids_, bin_of_, wi_counts_, params, nodes_, decisions_, cursors_,
                        child_centroids_, out, boxes_out);
        launch(bin_medium_, grid.medium_groups, shape_.wg_large_medium, Stage::medium, Kind::bin);
        // A medium task of one group was split and partitioned by that group
        // (kernels/build/bin.cl); only tasks of several groups are left.
        if (grid.medium_spans_groups) {
            set_kernel_args(split_medium_, counts, stage_tasks_, tasks, partials_, partial_ids_,
                            reduced_, reduced_ids_, params, nodes_, decisions_, cursors_,
                            child_centroids_);
            launch(split_medium_, grid.medium_tasks, shape_.wg_large_medium, Stage::medium,
                   Kind::split);
            set_kernel_args(partition_medium_, counts, groups_, stage_tasks_, tasks, decisions_,
                            bin_of_, in, out, boxes_in, boxes_out, wi_counts_, cursors_,
                            child_centroids_, params);
            launch(partition_medium_, grid.medium_groups, shape_.wg_large_medium, Stage::medium,
                   Kind::partition);
        }
    }
    const int node_capacity = 2 * capacity_;
    const int plan_groups = ceil_div(grid.tasks, shape_.plan_tasks_per_group);
    if (plan_groups == 1) {
        set_kernel_args(emit_level_, counts, tasks, decisions_, cursors_, params, node_capacity,
                        task_capacity_, child_centroids_, subtrees_, p, nodes_, node_aux_,
                        tasks_[1 - p], stage_tasks_, groups_, reduce_map_, group_capacity_, totals_,
                        next);
        launch(emit_level_, 1, shape_.wg_plan, Stage::other, Kind::other);
    } else {
        set_kernel_args(emit_count_, counts, tasks, decisions_, cursors_, params, emit_partials_);
        launch(emit_count_, plan_groups, shape_.wg_plan, Stage::other, Kind::other);
        set_kernel_args(emit_write_, counts, tasks, decisions_, cursors_, params, node_capacity,
                        task_capacity_, emit_partials_, plan_partials_, child_centroids_, subtrees_,
                        p, nodes_, node_aux_, tasks_[1 - p], totals_);
        launch(emit_write_, plan_groups, shape_.wg_plan, Stage::other, Kind::other);
        launch_plan_write(plan_groups, counts, next, tasks_[1 - p], params);
    }
}

DeviceBvh GpuBuilder::build(const DeviceTriangles& input) {
    const cl::Buffer& triangles = input.buffer;
    const int n = input.count;
    const auto start = std::chrono::steady_clock::now();
    launches_.clear();
    levels_.clear();
    timings_ = {};
    timings_.on_device = true;
    reserve(n);
    DeviceBvh result{nodes_, out_indices_, 0, n};
    last_ = result;
    last_max_depth_ = 0;
    if (n == 0) return result;

    auto& q = cl_.queue();
    const BuildParams params = settings_.to_params();
    check_cl(q.enqueueFillBuffer(first_bad_, n, 0, sizeof(int)), "clEnqueueFillBuffer(first_bad)");
    check_cl(q.enqueueFillBuffer(totals_, 0, 0, sizeof(BuildTotals)),
             "clEnqueueFillBuffer(build totals)");

    const int per_group = ceil_div(n, shape_.bounds_groups);
    set_kernel_args(prim_bounds_, triangles, n, per_group, boxes_[0], indices_[0], bounds_partials_,
                    first_bad_);
    launch(prim_bounds_, shape_.bounds_groups, shape_.wg_plan, Stage::other, Kind::other);
    set_kernel_args(reduce_bounds_, bounds_partials_, shape_.bounds_groups, root_box_,
                    root_centroids_);
    launch(reduce_bounds_, 1, shape_.wg_plan, Stage::other, Kind::other);
    // The root is planned as the one child of a level before it, whose counts plan_root
    // writes where level 1's will go.
    set_kernel_args(plan_root_, tasks_[0], root_centroids_, first_bad_, n, params, emit_partials_,
                    plan_partials_, subtrees_, counters_[1]);
    launch(plan_root_, 1, shape_.wg_plan, Stage::other, Kind::other);
    launch_plan_write(1, counters_[1], counters_[0], tasks_[0], params);
    check_cl(read_counters(0).wait(), "clWaitForEvents(level counters)");
    LevelCounters c = counts_read_[0];
    if (c.first_bad < n)
        throw Error("triangle " + std::to_string(c.first_bad) +
                    " has a non-finite vertex (nan or inf)");
    check_status(c, 0);

    // Level 0 is sized exactly. With overlap_levels, level L runs while the host waits for
    // its counts (read behind level L - 1, and exact), from which it sizes level L + 1 and
    // queues it, so the device does not wait for the host between levels; else the host
    // waits for each level's counts before it queues the level, sized exactly.
    const LevelGrid::Capacities capacity{task_capacity_, group_capacity_};
    const bool overlap = shape_.overlap_levels;
    int level = 0;
    cl::Event counts_below;  // the read of level + 1's counts
    // A level of small nodes alone (the root's, or below the last level's splits) runs no
    // launch of its own; it is kept for its counts (the subtrees' work in reel bench).
    if (c.tasks + c.small_tasks > 0) levels_.push_back(c);
    if (c.tasks > 0) {
        launch_level(0, LevelGrid::exact(c), params);
        counts_below = read_counters(1);
    }
    while (c.tasks > 0) {
        cl::Event counts_after;
        if (overlap && c.large_tasks + c.medium_tasks > 0) {  // else the level below is empty
            launch_level(level + 1, LevelGrid::below(c, shape_, settings_, capacity), params);
            counts_after = read_counters(level + 2);
        }
        check_cl(counts_below.wait(), "clWaitForEvents(level counters)");
        ++level;
        c = counts_read_[level & 1];
        counts_below = counts_after;
        check_status(c, level);
        if (c.tasks + c.small_tasks > 0) levels_.push_back(c);
        if (c.tasks == 0) break;
        if (level > settings_.max_depth) {
            finish_queues();
            throw InternalError("gpu builder: more levels than the depth cap allows");
        }
        if (!overlap) {
            launch_level(level, LevelGrid::exact(c), params);
            counts_below = read_counters(level + 1);
        }
    }

    // Every subtree the levels recorded, in one launch, then placed after the levels' c.nodes
    // nodes (kernels/build/subtree.cl).
    if (c.subtrees > 0) {
        set_kernel_args(build_subtrees_, c.subtrees, subtrees_, params, boxes_[0], boxes_[1],
                        indices_[0], indices_[1], bin_of_, scratch_nodes_, out_indices_,
                        subtree_nodes_, totals_);
        launch(build_subtrees_, ceil_div(c.subtrees, shape_.wg_small), shape_.wg_small,
               Stage::small, Kind::bin);
        set_kernel_args(place_subtrees_, c.subtrees, c.nodes, subtrees_, subtree_nodes_,
                        scratch_nodes_, nodes_, node_aux_, totals_);
        launch(place_subtrees_, ceil_div(c.subtrees, shape_.plan_tasks_per_group), shape_.wg_plan,
               Stage::small, Kind::other);
    }
    // The levels' leaves; the subtrees' are final, and their roots are among the first c.nodes.
    set_kernel_args(finalize_leaves_, c.nodes, nodes_, node_aux_, indices_[0], indices_[1],
                    boxes_[0], boxes_[1], out_indices_);
    launch(finalize_leaves_, ceil_div(c.nodes, shape_.wg_plan), shape_.wg_plan, Stage::other,
           Kind::other);
    // In order: the last of the build's commands, so all of them are done when it is.
    BuildTotals totals{};
    check_cl(q.enqueueReadBuffer(totals_, CL_TRUE, 0, sizeof(BuildTotals), &totals),
             "clEnqueueReadBuffer(build totals)");
    last_max_depth_ = totals.max_depth;
    // The counts of the level below the last, read for a level that turned out empty.
    if (counts_below()) check_cl(counts_below.wait(), "clWaitForEvents(level counters)");
    collect_timings();
    timings_.levels = level;
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.node_count = c.subtrees > 0 ? totals.nodes : c.nodes;
    last_ = result;
    return result;
}

TreeStats GpuBuilder::last_tree_stats() {
    TreeStats s;
    if (last_.node_count == 0) return s;
    if (!tree_stats_()) {
        s = tree_stats(download(cl_, last_, BvhParts::nodes), settings_);
        return s;
    }
    const int groups = shape_.bounds_groups;
    const int per_group = ceil_div(last_.node_count, groups);
    set_kernel_args(tree_stats_, last_.node_count, per_group, last_.nodes, settings_.k_traversal,
                    settings_.k_intersect, sah_partials_, count_partials_);
    launch_kernel(cl_.queue(), tree_stats_, std::size_t(groups) * shape_.wg_plan, shape_.wg_plan);
    std::vector<double> sah(groups);
    std::vector<cl_int4> counts(groups);
    auto& q = cl_.queue();
    check_cl(q.enqueueReadBuffer(sah_partials_, CL_FALSE, 0, groups * sizeof(double), sah.data()),
             "clEnqueueReadBuffer(tree stats)");
    check_cl(
        q.enqueueReadBuffer(count_partials_, CL_TRUE, 0, groups * sizeof(cl_int4), counts.data()),
        "clEnqueueReadBuffer(tree stats)");
    s.nodes = last_.node_count;
    s.max_depth = last_max_depth_;
    for (int g = 0; g < groups; ++g) {  // in group order: the same bits every time
        s.sah_cost += sah[g];
        s.leaves += counts[g].s[0];
        s.triangles += counts[g].s[1];
        s.max_leaf_tris = std::max(s.max_leaf_tris, static_cast<int>(counts[g].s[2]));
    }
    s.avg_leaf_tris = s.leaves > 0 ? static_cast<double>(s.triangles) / s.leaves : 0.0;
    return s;
}

void GpuBuilder::collect_timings() {
    for (const Launch& l : launches_) {
        const double ms = event_ms(l.event);
        timings_.device_ms += ms;
        switch (l.stage) {
            case Stage::large:
                timings_.large_ms += ms;
                break;
            case Stage::medium:
                timings_.medium_ms += ms;
                break;
            case Stage::small:
                timings_.small_ms += ms;
                break;
            case Stage::other:
                break;
        }
        switch (l.kind) {
            case Kind::bin:
                timings_.bin_ms += ms;
                break;
            case Kind::split:
                timings_.split_ms += ms;
                break;
            case Kind::partition:
                timings_.partition_ms += ms;
                break;
            case Kind::other:
                timings_.other_ms += ms;
                break;
        }
    }
    timings_.launches = static_cast<int>(launches_.size());
}

}  // namespace reel
