#include "renderer/bench/gpu_time_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bvh/gpu_launch_plan.h"
#include "bvh/gpu_launch_shape.h"
#include "bvh/level_grid.h"
#include "kernels/host/error.h"
#include "renderer/plot/csv_table.h"

namespace reel {
namespace {

// Groups of the level's emission and planning (kernels/build/plan.h): one runs them all
// in one launch (emit_level), more take emit_count, emit_write and plan_write.
long long plan_groups(const LevelWork& l, const GpuLaunchShape& shape) {
    return plan_groups_for(l.tasks, shape);
}

// The grid level i is launched for: its exact counts, or with overlap_levels (GPUs) the
// bounds the level above gives (bvh/level_grid.h), which may launch stages that turn out
// empty.
LevelGrid launched_grid(std::span<const LevelWork> levels, std::size_t i,
                        const GpuLaunchShape& shape, const BuildSettings& settings) {
    if (i == 0 || !shape.overlap_levels) return LevelGrid::exact(counters_of(levels[i]));
    const LevelGrid::Capacities unlimited{1 << 30, 1 << 30};
    return LevelGrid::below(counters_of(levels[i - 1]), shape, settings, unlimited);
}

// Dependent global-memory round trips of a level's emission and planning, each work-item
// on its share of a group's tasks: count, write, count the children, write them, fill the
// group map (emit_level); the three-kernel path adds a read of the other groups' partials
// to each kernel.
int planning_round_trips(const LevelWork& l, const GpuLaunchShape& shape) {
    return plan_groups(l, shape) == 1 ? 5 : 8;
}

}  // namespace

// The launch shape the builder picks on any GPU (bvh/gpu_launch_shape.cpp), for the default
// settings' bins.
GpuLaunchShape modelled_gpu_shape() {
    DeviceDescription gpu;
    gpu.is_gpu = true;
    gpu.local_mem_bytes = 48 * 1024;
    const BuildSettings defaults;
    return GpuLaunchShape::for_device(gpu, std::max(defaults.bins, defaults.top_bins),
                                      defaults.subtree_bins_max());
}

const std::vector<GpuSpec>& known_gpus() {
    static const std::vector<GpuSpec> gpus = [] {
        std::vector<GpuSpec> g(4);
        g[0].name = "h100-sxm", g[0].title = "NVIDIA H100 SXM5 80 GB";
        g[0].bandwidth_gb_s = 3350, g[0].sms = 132;
        g[1].name = "h100-pcie", g[1].title = "NVIDIA H100 PCIe 80 GB";
        g[1].bandwidth_gb_s = 2000, g[1].sms = 114;
        g[2].name = "h200", g[2].title = "NVIDIA H200 141 GB";
        g[2].bandwidth_gb_s = 4800, g[2].sms = 132;
        g[3].name = "a100-sxm", g[3].title = "NVIDIA A100 SXM4 80 GB";
        g[3].bandwidth_gb_s = 2039, g[3].sms = 108;
        return g;
    }();
    return gpus;
}

const GpuSpec& gpu_spec(const std::string& name) {
    std::string names;
    for (const GpuSpec& g : known_gpus()) {
        if (g.name == name) return g;
        names += (names.empty() ? "" : ", ") + g.name;
    }
    throw Error("--gpu-model: unknown GPU '" + name + "' (known: " + names + ")");
}

std::vector<LevelWork> gpu_level_work(std::span<const LevelWork> levels) {
    const GpuLaunchShape shape = modelled_gpu_shape();
    std::vector<LevelWork> out(levels.begin(), levels.end());
    for (LevelWork& l : out) {
        const long long binned = l.triangles - l.small_triangles;
        const int staged = l.large_tasks + l.medium_tasks;
        // The counters split tasks, not triangles, between the stages; a level holding both
        // (one or two levels of a build) shares its binned triangles by task count.
        const double large_share = staged > 0 ? double(l.large_tasks) / staged : 0.0;
        const long long large_tris = std::llround(large_share * double(binned));
        l.large_groups =
            l.large_tasks == 0
                ? 0
                : static_cast<int>(std::max<long long>(
                      l.large_tasks, ceil_div(large_tris, shape.tris_per_group_large)));
        l.medium_groups =
            l.medium_tasks == 0
                ? 0
                : static_cast<int>(std::max<long long>(
                      l.medium_tasks, ceil_div(binned - large_tris, shape.tris_per_group_medium)));
        l.reduce_groups =
            l.large_tasks == 0 ? 0 : static_cast<int>(ceil_div(l.large_groups, shape.reduce_fanin));
    }
    return out;
}

GpuBuildPrediction predict_gpu_build(const GpuSpec& gpu, std::span<const LevelWork> measured,
                                     long long triangles, long long nodes,
                                     const BuildSettings& settings) {
    const GpuLaunchShape shape = modelled_gpu_shape();
    const std::vector<LevelWork> levels = gpu_level_work(measured);
    const BuildTraffic traffic =
        estimate_build_traffic(triangles, nodes, levels, settings, shape.shared_bin_atomics);
    const double bytes_per_ms = gpu.bandwidth_gb_s * gpu.bandwidth_efficiency * 1e6;
    GpuBuildPrediction p;
    p.levels = static_cast<int>(levels.size());
    p.bytes = traffic.total_bytes;
    p.memory_ms = (traffic.bounds_bytes + traffic.finalize_bytes) / bytes_per_ms;
    // What the builder launches (bvh/gpu_launch_plan.h): before the levels, each level as
    // launched, and after them (the tree statistics that follow are not part of the timed
    // build).
    p.launches = static_cast<int>(root_launches(shape).size());
    // plan_root's counters, then one read per level; with overlap_levels the host reads a
    // level's counts while the level runs, which is taken to hide them, and waits once more
    // at the end.
    p.sync_ms = gpu.sync_us * 1e-3 * (shape.overlap_levels ? 2 : 1);
    auto fill_of = [&](long long groups) {
        return std::clamp(static_cast<double>(groups) / gpu.sms, 1.0 / gpu.sms, 1.0);
    };
    const double nodes_per_triangle =
        triangles > 0 ? static_cast<double>(nodes) / static_cast<double>(triangles) : 0.0;
    double subtrees_bytes = 0;  // of every level's subtrees, all in one launch at the end
    long long subtree_groups = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const LevelWork& l = levels[i];
        const double subtree_part = subtree_bytes(l, nodes_per_triangle);
        subtrees_bytes += subtree_part;
        subtree_groups += ceil_div(l.small_tasks, shape.wg_small);
        const double fill = fill_of(l.large_groups + l.medium_groups);
        p.memory_ms += (traffic.level_bytes[i] - subtree_part) / (bytes_per_ms * fill);
        p.launches += static_cast<int>(
            level_launches(launched_grid(levels, i, shape, settings), shape).size());
        // Each work-item plans its share of its group's tasks and fills its share of the
        // group-map entries, one latency for each.
        const long long workers = plan_groups(l, shape) * shape.wg_plan;
        const long long per_worker =
            ceil_div(std::max(1, l.tasks), workers) * planning_round_trips(l, shape) +
            ceil_div(l.large_groups + l.medium_groups, workers);
        p.planning_ms += static_cast<double>(per_worker) * gpu.memory_latency_us * 1e-3;
        if (!shape.overlap_levels && l.tasks > 0) p.sync_ms += gpu.sync_us * 1e-3;
    }
    if (subtree_groups > 0) {  // build_subtrees and place_subtrees, once for the whole build
        p.memory_ms += subtrees_bytes / (bytes_per_ms * fill_of(subtree_groups));
        const double largest_small = std::max(2, settings.small_threshold - 1);
        p.subtree_ms = largest_small * std::log2(std::max(2.0, largest_small / 4.0)) *
                       gpu.subtree_op_ns * 1e-6;
    }
    int subtree_count = 0;
    for (const LevelWork& l : levels) subtree_count += l.small_tasks;
    p.launches += final_launch_count(subtree_count);
    p.launch_ms = p.launches * gpu.launch_us * 1e-3;
    return p;
}

const std::vector<std::string>& gpu_model_csv_columns() {
    static const std::vector<std::string> columns = {
        "scene",       "frame",       "triangles",       "gpu",      "memory_ms", "launch_ms",
        "planning_ms", "sync_ms",     "subtree_ms",      "launches", "levels",    "predicted_ms",
        "goal_ms",     "measured_ms", "measured_device", "builder"};
    return columns;
}

std::vector<std::string> gpu_model_csv_row(const std::string& scene, int frame, long long triangles,
                                           const GpuSpec& gpu, const GpuBuildPrediction& p,
                                           double measured_ms, const std::string& measured_device) {
    return {scene,
            csv_number(frame),
            csv_number(static_cast<long long>(triangles)),
            gpu.name,
            csv_number(p.memory_ms),
            csv_number(p.launch_ms),
            csv_number(p.planning_ms),
            csv_number(p.sync_ms),
            csv_number(p.subtree_ms),
            csv_number(p.launches),
            csv_number(p.levels),
            csv_number(p.total_ms()),
            csv_number(kGpuBuildGoalMs),
            csv_number(measured_ms),
            measured_device,
            p.builder};
}

std::string gpu_model_assumptions(const GpuSpec& g) {
    const GpuLaunchShape shape = modelled_gpu_shape();
    char text[2048];
    std::snprintf(
        text, sizeof text,
        "- %s: %.0f GB/s published DRAM bandwidth, %d SMs; the rest is assumed, not measured.\n"
        "- Memory: each level's modelled bytes (bytes_model.h, with the work-groups of the GPU "
        "launch shape: %d triangles a group, %d subtrees a group) at %.0f%% of that bandwidth, "
        "scaled by the share of the SMs the level's work-groups fill (per level, not per "
        "kernel).\n"
        "- Launches: %.1f us per kernel; every launch waits for the one before.\n"
        "- Planning: groups of %d tasks and %d work-items (one launch for a level of one "
        "group, three for more), each work-item waiting %.2f us of memory latency per pass "
        "over its share: 5 passes (8 with more than one group) and its share of the group "
        "map.\n"
        "- Host sync: %.0f us for the read of the root's level counters and the wait at the "
        "end; the host reads each later level's while it runs (overlap_levels), taken to "
        "hide them. A level is launched for the bounds the level above gives, so stages that "
        "turn out empty are launched too.\n"
        "- Subtrees: every small node of the build in one launch after the last level (its "
        "bytes at the fill of all the subtrees' groups), which waits for one subtree of the "
        "largest small size, size x log2(size / 4) steps at %.0f ns.\n"
        "- Not modelled: local-atomic contention in binning, caches, overlap between "
        "launches. The terms add.\n",
        g.title.c_str(), g.bandwidth_gb_s, g.sms, shape.tris_per_group_large, shape.wg_small,
        100 * g.bandwidth_efficiency, g.launch_us, shape.plan_tasks_per_group, shape.wg_plan,
        g.memory_latency_us, g.sync_us, g.subtree_op_ns);
    return text;
}

}  // namespace reel
