#pragma once
// The device builder's buffers, grouped by the stage that writes them, and sized once for the
// largest frame so far (never per level). Every kernel's bind function
// (bvh/gpu_build_kernels.h) takes its arguments from here.

#include <array>

#include "bvh/build_settings.h"
#include "bvh/gpu_launch_shape.h"
#include "kernels/host/context.h"

namespace reel {

// How much one reserve() holds: triangles, and what the levels may need of each record.
struct GpuBuildCapacity {
    int triangles = 0;
    int tasks = 0;          // a level's tasks (each holds more than leaf_size triangles)
    int groups = 0;         // binning groups of a level
    int stage_tasks = 0;    // large and medium tasks of a level
    int reduce_groups = 0;  // the large stage's reduction groups
    int plan_groups = 0;    // planning groups of a level
    int nodes() const { return 2 * triangles; }

    static GpuBuildCapacity for_triangles(int n, const BuildSettings& settings,
                                          const GpuLaunchShape& shape);
};

// Step 0: each bounds group's partial, the root's box and centroid bounds, the first
// non-finite triangle.
struct BoundsBuffers {
    cl::Buffer partials, root_box, root_centroids, first_bad;
};

// Ping-pong by level parity: triangle ids and their boxes in the same order (boxes[p][i] is the
// box of indices[p][i]), the level's tasks, and its counts (LevelCounters: level L's in
// counters[L & 1], which its planning reads, the next level's in the other).
struct LevelBuffers {
    std::array<cl::Buffer, 2> indices, boxes, tasks, counters;
};

// The binning of the large and medium stages: each group's partial bins and id range, the
// large stage's reduced ones, each triangle's bins (x, y, z), each work-item's bin counts.
struct BinBuffers {
    cl::Buffer partials, partial_ids, reduced, reduced_ids, bin_of, wi_counts;
};

// Per task: its split, its partition cursors at both ends, its children's centroid bounds.
struct SplitBuffers {
    cl::Buffer decisions, cursors, child_centroids;
};

// The next level's plan: stage tasks, binning and reduction group maps, and each planning
// group's emit and plan counts.
struct PlanBuffers {
    cl::Buffer stage_tasks, groups, reduce_map, emit_partials, plan_partials;
};

// The small stage: the subtree records, each subtree's node count and its nodes before placing.
struct SmallStageBuffers {
    cl::Buffer subtrees, subtree_nodes, scratch_nodes;
};

// The tree: nodes, what finalize_leaves does with each, the sorted triangle ids, and the
// BuildTotals read once at the end.
struct TreeBuffers {
    cl::Buffer nodes, node_aux, out_indices, totals;
};

struct GpuBuildBuffers {
    GpuBuildCapacity capacity;
    BoundsBuffers bounds;
    LevelBuffers level;
    BinBuffers bins;
    SplitBuffers split;
    PlanBuffers plan;
    SmallStageBuffers small;
    TreeBuffers tree;

    GpuBuildBuffers() = default;
    GpuBuildBuffers(ClContext& cl, const GpuBuildCapacity& capacity, const BuildSettings& settings,
                    const GpuLaunchShape& shape);
};

// One level's view of the ping-pong buffers: what it reads and what it writes for the next.
struct LevelView {
    int parity;
    const cl::Buffer &counts, &next_counts;
    const cl::Buffer &tasks, &next_tasks;
    const cl::Buffer &indices_in, &indices_out;
    const cl::Buffer &boxes_in, &boxes_out;

    static LevelView of(const LevelBuffers& b, int level) {
        const int p = level & 1, q = 1 - p;
        return {p,          b.counters[p], b.counters[q], b.tasks[p],
                b.tasks[q], b.indices[p],  b.indices[q],  b.boxes[p],
                b.boxes[q]};
    }
};

}  // namespace reel
