#pragma once
// A model of the global-memory bytes one device build moves (reads + writes), from the
// per-level counters the builder reads back anyway. It is the numerator of the build's
// bandwidth floor: bytes / (the device's measured copy bandwidth).
//
// What each pass touches (kernels/build/, struct sizes from kernels/shared/):
// - prim_bounds, once: read each Triangle (48 B), write its Aabb (32 B) and index (4 B).
// - per level, over the triangles of its large and medium tasks (LevelCounters::triangles
//   minus small_triangles), ids and boxes both in index order: binning reads index + box
//   (36 B) and writes the triangle's three bins (4 B); the partition takes its side counts
//   from the binning work-items' own counts (a few KB per group, not counted) and its scatter
//   reads the bins, index and box (40 B) and writes index and box (36 B): 116 B per
//   triangle. With `recount_sides` (the GPU shape, whose groups share one bin row) the
//   partition first reads the bins once more to count the sides: 120 B. Tasks that the SAH
//   turns into leaves skip the partition, so this is an upper bound.
// - per level, over the triangles of its small nodes, each finished as a whole subtree in
//   place after the last level (kernels/build/small_stage.h): index + box read once (36 B), every
//   split below working in cache, and the final index written (4 B): 40 B per triangle; each
//   subtree node is written to scratch, read and written to its slot (96 B). The subtrees'
//   nodes are not counted per level; the model gives them the nodes' share of the small
//   triangles (nodes x small triangles / triangles). Counted with the level that made them
//   (subtree_bytes() gives the part).
// - per level, per work-group of the large and medium stages: its partial bins (3 axes x
//   bins x 48 B + a 16 B header) written once and read once by the merge, plus its group
//   map record (16 B) written by planning and read by bin and partition; per cross-group
//   reduction group the same partial-bin record written and read once more. The medium
//   groups' partials are counted only for a level whose launch plan (bvh/gpu_launch_plan.h,
//   for its exact counts) runs split_medium: otherwise each medium task is one group's, which
//   splits its node from its local bins (kernels/build/bin_pass.h); when it runs, all of the
//   level's medium groups are counted, an upper bound. Large nodes
//   (above large_threshold, hence above top_bins_threshold) bin with top_bins; medium groups
//   are counted with the bins of the level's mean task size (bins_for_count).
// - per level, per task: the task record (48 B) read by bin, split, partition and emission,
//   its split decision (16 B) written and read, its children's centroid bounds (64 B) cleared,
//   written by the partition and read by emission, its node (32 B), two child tasks (96 B) and
//   its two cursors (8 B): 424 B.
// - finalize_leaves, once: read every node and its aux word (36 B); per triangle read the
//   level's index, write the output index, and read its box for emitted leaves (40 B).
// The subtree stage's work inside a subtree stays in cache and is not counted.

#include <span>
#include <vector>

#include "bvh/build_settings.h"
#include "kernels/shared/build_types.h"

namespace reel {

// The part of LevelCounters the model needs.
struct LevelWork {
    long long triangles = 0;        // sum of the level's task counts
    long long small_triangles = 0;  // the part of them in small nodes (subtrees)
    int tasks = 0;
    int large_groups = 0, medium_groups = 0;
    int reduce_groups = 0;  // cross-group reduction work-groups (large stage)
    int large_tasks = 0, medium_tasks = 0, small_tasks = 0;  // per stage (gpu_time_model.h)
};

std::vector<LevelWork> level_work(std::span<const LevelCounters> levels);
// The level's counters again, with the fields that LevelWork leaves out zero.
LevelCounters counters_of(const LevelWork& level);

struct BuildTraffic {
    double bounds_bytes = 0;          // prim_bounds
    double finalize_bytes = 0;        // finalize_leaves
    std::vector<double> level_bytes;  // per level, in level order
    double total_bytes = 0;           // all of the above
};

// Per-triangle and per-record byte counts of the model (see above), for tests and the report.
constexpr double kLevelBytesPerTriangle = 116;
constexpr double kRecountBytesPerTriangle = 4;
constexpr double kSubtreeBytesPerTriangle = 40;
constexpr double kSubtreeBytesPerNode = 96;
constexpr double kTaskBytes = 424;
constexpr double kGroupMapBytes = 3 * 16;
constexpr double kBoundsBytesPerTriangle = 48 + 32 + 4;
constexpr double kFinalizeBytesPerNode = 36;
constexpr double kFinalizeBytesPerTriangle = 40;
double partial_bins_bytes(int bins);  // one group's record: 3 x bins x 48 + 16
// The part of a level's bytes that its small nodes' subtrees move, with `nodes_per_triangle`
// of the build.
double subtree_bytes(const LevelWork& level, double nodes_per_triangle);

// `triangles`: the build's input size; `nodes`: nodes emitted; `settings`: the build's bins,
// top_bins and top_bins_threshold; `recount_sides`: the partition counts sides itself (GPU
// launch shape, GpuLaunchShape::shared_bin_atomics).
BuildTraffic estimate_build_traffic(long long triangles, long long nodes,
                                    std::span<const LevelWork> levels,
                                    const BuildSettings& settings, bool recount_sides = false);

}  // namespace reel
