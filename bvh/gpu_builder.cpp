#include "bvh/gpu_builder.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>

#include "kernels/host/kernel_args.h"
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

// The program's -D switches: the launch shape's, and the small stage's rows sized by what its
// nodes use, not by top_bins.
std::string program_defines(const BuildSettings& settings, const GpuLaunchShape& shape) {
    return shape.defines(std::max(settings.bins, settings.top_bins)) +
           " -D REEL_SUBTREE_BINS=" + std::to_string(settings.subtree_bins_max());
}

}  // namespace

GpuBuilder::GpuBuilder(ClContext& cl, const BuildSettings& settings)
    : GpuBuilder(cl, settings, shape_for(cl, settings)) {}

GpuBuilder::GpuBuilder(ClContext& cl, const BuildSettings& settings, const GpuLaunchShape& shape)
    : cl_(cl),
      settings_(validated(settings)),
      shape_(shape),
      kernels_(cl, program_defines(settings_, shape)),
      stats_(cl, shape.bounds_groups, shape.wg_plan, shape.strided_loops) {}

void GpuBuilder::reserve(int n) {
    if (n <= buffers_.capacity.triangles) return;
    buffers_ = GpuBuildBuffers(cl_, GpuBuildCapacity::for_triangles(n, settings_, shape_),
                               settings_, shape_);
}

void GpuBuilder::launch(const PlannedLaunch& planned) {
    cl::Kernel& kernel = kernels_[planned.kernel];
    launches_.push_back(
        {launch_kernel(cl_.queue(), kernel, planned.groups * planned.local, planned.local),
         planned.stage, planned.kind});
}

cl::Event GpuBuilder::read_counters(int level) {
    // On the readback queue, behind the last launch so far (the planning that wrote these
    // counts), so that launches queued after it do not wait for the read: with overlap_levels
    // the next level's are, and PoCL took 15-50 us to pass a read between two kernels.
    const std::vector<cl::Event> planned{launches_.back().event};
    check_cl(cl_.queue().flush(), "clFlush(gpu build)");  // the read waits for its commands
    cl::Event done;
    auto& q = cl_.readback_queue();
    check_cl(q.enqueueReadBuffer(buffers_.level.counters[level & 1], CL_FALSE, 0,
                                 sizeof(LevelCounters), &counts_read_[level & 1], &planned, &done),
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

void GpuBuilder::launch_all(const std::vector<PlannedLaunch>& plan, const BindContext& c) {
    for (const PlannedLaunch& l : plan) {
        kernels_.bind(l, c);
        launch(l);
    }
}

void GpuBuilder::launch_root(const cl::Buffer& triangles, int n, const BuildParams& params) {
    // The root is planned as the one child of a level before it, whose counts plan_root
    // writes where level 1's will go.
    launch_all(root_launches(shape_),
               {buffers_, shape_, params, LevelView::of(buffers_.level, -1), &triangles, n, 0, 0});
}

void GpuBuilder::launch_level(int level, const LevelGrid& grid, const BuildParams& params) {
    launch_all(level_launches(grid, shape_),
               {buffers_, shape_, params, LevelView::of(buffers_.level, level), nullptr, 0, 0, 0});
}

void GpuBuilder::launch_final(int level, const LevelCounters& last, const BuildParams& params) {
    launch_all(final_launches(last.subtrees, last.nodes, shape_),
               {buffers_, shape_, params, LevelView::of(buffers_.level, level), nullptr, 0,
                last.subtrees, last.nodes});
}

DeviceBvh GpuBuilder::build(const DeviceTriangles& input) {
    const auto start = std::chrono::steady_clock::now();
    launches_.clear();
    levels_.clear();
    timings_ = {};
    timings_.on_device = true;
    reserve(input.count);
    last_ = {buffers_.tree.nodes, buffers_.tree.out_indices, 0, input.count};
    last_max_depth_ = 0;
    if (input.count == 0) return last_;
    last_ = build_levels(input.buffer, input.count);
    collect_timings();
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return last_;
}

DeviceBvh GpuBuilder::build_levels(const cl::Buffer& triangles, int n) {
    auto& q = cl_.queue();
    const BuildParams params = settings_.to_params();
    check_cl(q.enqueueFillBuffer(buffers_.bounds.first_bad, n, 0, sizeof(int)),
             "clEnqueueFillBuffer(first_bad)");
    check_cl(q.enqueueFillBuffer(buffers_.tree.totals, 0, 0, sizeof(BuildTotals)),
             "clEnqueueFillBuffer(build totals)");
    launch_root(triangles, n, params);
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
    const LevelGrid::Capacities capacity{buffers_.capacity.tasks, buffers_.capacity.groups};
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
    timings_.levels = level;

    // Every subtree the levels recorded, placed after the levels' c.nodes nodes, and the
    // levels' leaves (kernels/build/small_stage.h, finalize.h).
    launch_final(level, c, params);
    // In order: the last of the build's commands, so all of them are done when it is.
    BuildTotals totals{};
    check_cl(q.enqueueReadBuffer(buffers_.tree.totals, CL_TRUE, 0, sizeof(BuildTotals), &totals),
             "clEnqueueReadBuffer(build totals)");
    last_max_depth_ = totals.max_depth;
    // The counts of the level below the last, read for a level that turned out empty.
    if (counts_below()) check_cl(counts_below.wait(), "clWaitForEvents(level counters)");
    return {buffers_.tree.nodes, buffers_.tree.out_indices, c.subtrees > 0 ? totals.nodes : c.nodes,
            n};
}

TreeStats GpuBuilder::last_tree_stats() { return stats_.of(last_, settings_, last_max_depth_); }

void GpuBuilder::collect_timings() {
    // Where each launch's time is counted, by BuildStage and by LaunchKind (in their order).
    double* const by_stage[] = {&timings_.large_ms, &timings_.medium_ms, &timings_.small_ms,
                                nullptr};
    double* const by_kind[] = {&timings_.bin_ms, &timings_.split_ms, &timings_.partition_ms,
                               &timings_.other_ms};
    for (const Launch& l : launches_) {
        const double ms = event_ms(l.event);
        timings_.device_ms += ms;
        if (double* stage = by_stage[static_cast<int>(l.stage)]) *stage += ms;
        *by_kind[static_cast<int>(l.kind)] += ms;
    }
    timings_.launches = static_cast<int>(launches_.size());
}

}  // namespace reel
