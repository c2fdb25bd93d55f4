#include "renderer/bench/bytes_model.h"

#include <algorithm>

#include "bvh/gpu_launch_plan.h"
#include "bvh/level_grid.h"
#include "kernels/shared/bin.h"

namespace reel {

static_assert(sizeof(Bin) == 48 && sizeof(IdRange) == 16, "the model counts 48 B bins");
static_assert(sizeof(BuildTask) == 48 && sizeof(SplitDecision) == 16 && sizeof(GroupMap) == 16,
              "the model's per-task and per-group bytes follow these sizes");

std::vector<LevelWork> level_work(std::span<const LevelCounters> levels) {
    std::vector<LevelWork> out;
    out.reserve(levels.size());
    for (const LevelCounters& c : levels)
        out.push_back({c.triangles, c.small_triangles, c.tasks, c.large_groups, c.medium_groups,
                       c.reduce_groups, c.large_tasks, c.medium_tasks, c.small_tasks});
    return out;
}

LevelCounters counters_of(const LevelWork& l) {
    LevelCounters c{};
    c.tasks = l.tasks;
    c.large_tasks = l.large_tasks;
    c.medium_tasks = l.medium_tasks;
    c.small_tasks = l.small_tasks;
    c.large_groups = l.large_groups;
    c.medium_groups = l.medium_groups;
    c.reduce_groups = l.reduce_groups;
    c.triangles = static_cast<int>(l.triangles);
    c.small_triangles = static_cast<int>(l.small_triangles);
    return c;
}

namespace {

// Whether the level's launch plan, for its exact counts, splits its medium tasks from the
// groups' partial bins (split_medium); the plan's local sizes do not matter here.
bool splits_medium_from_partials(const LevelWork& l) {
    const std::vector<PlannedLaunch> plan =
        level_launches(LevelGrid::exact(counters_of(l)), GpuLaunchShape{});
    return std::any_of(plan.begin(), plan.end(),
                       [](const PlannedLaunch& p) { return p.kernel == GpuKernel::split_medium; });
}

}  // namespace

double partial_bins_bytes(int bins) { return 3.0 * bins * sizeof(Bin) + sizeof(IdRange); }

double subtree_bytes(const LevelWork& l, double nodes_per_triangle) {
    return (kSubtreeBytesPerTriangle + kSubtreeBytesPerNode * nodes_per_triangle) *
           static_cast<double>(l.small_triangles);
}

BuildTraffic estimate_build_traffic(long long triangles, long long nodes,
                                    std::span<const LevelWork> levels,
                                    const BuildSettings& settings, bool recount_sides) {
    BuildTraffic t;
    const BuildParams params = settings.to_params();
    const double large_partial = partial_bins_bytes(settings.top_bins);
    t.bounds_bytes = kBoundsBytesPerTriangle * static_cast<double>(triangles);
    t.finalize_bytes = kFinalizeBytesPerNode * static_cast<double>(nodes) +
                       kFinalizeBytesPerTriangle * static_cast<double>(triangles);
    t.total_bytes = t.bounds_bytes + t.finalize_bytes;
    const double nodes_per_triangle =
        triangles > 0 ? static_cast<double>(nodes) / static_cast<double>(triangles) : 0.0;
    for (const LevelWork& l : levels) {
        const long long mean_count = l.tasks > 0 ? l.triangles / l.tasks : 0;
        const double medium_partial =
            partial_bins_bytes(bins_for_count(static_cast<i32>(mean_count), params));
        const double small = static_cast<double>(l.small_triangles);
        // Every medium group's partial, written and read, when the plan splits from them (an
        // upper bound: the level's sole-group tasks, if any, write none).
        const double medium_partials = splits_medium_from_partials(l) ? 2.0 * l.medium_groups : 0.0;
        const double per_triangle =
            kLevelBytesPerTriangle + (recount_sides ? kRecountBytesPerTriangle : 0.0);
        const double bytes = per_triangle * (static_cast<double>(l.triangles) - small) +
                             subtree_bytes(l, nodes_per_triangle) +
                             l.large_groups * (2 * large_partial + kGroupMapBytes) +
                             l.medium_groups * kGroupMapBytes + medium_partials * medium_partial +
                             l.reduce_groups * 2 * large_partial + l.tasks * kTaskBytes;
        t.level_bytes.push_back(bytes);
        t.total_bytes += bytes;
    }
    return t;
}

}  // namespace reel
