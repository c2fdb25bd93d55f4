#include "bvh/level_grid.h"

#include <algorithm>

namespace reel {

LevelGrid LevelGrid::exact(const LevelCounters& c) {
    LevelGrid g;
    g.tasks = c.tasks;
    g.large_tasks = c.large_tasks;
    g.large_groups = c.large_groups;
    g.reduce_groups = c.reduce_groups;
    g.medium_tasks = c.medium_tasks;
    g.medium_groups = c.medium_groups;
    g.medium_spans_groups = c.medium_groups > c.medium_tasks;
    return g;
}

LevelGrid LevelGrid::below(const LevelCounters& c, const GpuLaunchShape& shape,
                           const BuildSettings& settings, Capacities capacity) {
    LevelGrid g;
    const int splitting = c.large_tasks + c.medium_tasks;
    if (splitting == 0) return g;  // small nodes finish as subtrees, leaves have no children
    // Triangles of the splitting tasks (the level's small nodes are not tasks): their
    // children's are a subset.
    const int triangles = c.triangles - c.small_triangles;
    g.tasks = std::min(2 * splitting, capacity.tasks);
    g.large_tasks = std::min(2 * c.large_tasks, g.tasks);
    // Children with n_i triangles take sum(ceil(n_i / t)) <= floor(sum(n_i) / t) + children
    // groups of t triangles.
    if (g.large_tasks > 0) {
        g.large_groups =
            std::min(triangles / shape.tris_per_group_large + g.large_tasks, capacity.groups);
        g.reduce_groups = g.large_groups / shape.reduce_fanin + g.large_tasks;
    }
    g.medium_tasks = g.tasks;
    // A medium task has at most large_threshold triangles: one group when that fits one.
    g.medium_spans_groups = settings.large_threshold > shape.tris_per_group_medium;
    g.medium_groups =
        g.medium_spans_groups
            ? std::min(triangles / shape.tris_per_group_medium + g.tasks, capacity.groups)
            : g.tasks;
    return g;
}

bool LevelGrid::covers(const LevelCounters& c) const {
    return c.tasks <= tasks && c.large_tasks <= large_tasks && c.large_groups <= large_groups &&
           c.reduce_groups <= reduce_groups && c.medium_tasks <= medium_tasks &&
           c.medium_groups <= medium_groups &&
           (c.medium_groups == c.medium_tasks || medium_spans_groups);
}

}  // namespace reel
