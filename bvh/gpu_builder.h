#pragma once
// The device builder: Sopin, Bogolepov and Ulyanov's GPU SAH BVH construction (GraphiCon
// 2011) on OpenCL. A task queue processed a whole level per launch, 3 x `bins` bins over
// centroid bounds, large/medium/small stages, split search and partition on the device.
// Per level the host launches kernels and reads back one LevelCounters record; no triangle
// data crosses to the host. See kernels/build/ for the kernels.

#include <array>
#include <vector>

#include "bvh/builder.h"
#include "bvh/gpu_launch_shape.h"
#include "bvh/level_grid.h"
#include "kernels/host/context.h"
#include "kernels/shared/build_types.h"

namespace reel {

class GpuBuilder : public DeviceBuilder {
  public:
    GpuBuilder(ClContext& cl, const BuildSettings& settings);
    GpuBuilder(ClContext& cl, const BuildSettings& settings, const GpuLaunchShape& shape);

    const char* name() const override { return kDeviceBuilder; }

    // Builds over the triangles in triangles.buffer (the host copy is not read). No triangle
    // data crosses to the host.
    DeviceBvh build(const DeviceTriangles& triangles) override;

    const GpuLaunchShape& launch_shape() const { return shape_; }

    // The counters of every level of the last build, in level order: each level with tasks,
    // and last, if any, the level of small nodes alone below them (which launches nothing).
    std::span<const LevelCounters> last_levels() const override { return levels_; }

    // Reduced over the nodes on the device (kernels/build/tree_stats.cl) where it has
    // cl_khr_fp64, else from the downloaded nodes.
    TreeStats last_tree_stats() override;

  private:
    enum class Stage { large, medium, small, other };
    enum class Kind { bin, split, partition, other };
    struct Launch {
        cl::Event event;
        Stage stage;
        Kind kind;
    };

    void reserve(int n);
    // Queues the read of level `level`'s counts into counts_read_[level & 1].
    cl::Event read_counters(int level);
    // Throws if the level's planning overflowed, after the launches queued behind it ran.
    void check_status(const LevelCounters& c, int level);
    // Waits for both queues: before a throw leaves launches or reads in flight on the buffers.
    void finish_queues();
    void launch(cl::Kernel& kernel, std::size_t groups, std::size_t local, Stage stage, Kind kind);
    // Queues every launch of level `level`, sized for `grid`.
    void launch_level(int level, const LevelGrid& grid, const BuildParams& params);
    // The planning of the next level's stages from the children that emit_write wrote.
    void launch_plan_write(int plan_groups, const cl::Buffer& level, const cl::Buffer& next,
                           const cl::Buffer& next_tasks, const BuildParams& params);
    void collect_timings();

    ClContext& cl_;
    BuildSettings settings_;
    GpuLaunchShape shape_;

    cl::Kernel prim_bounds_, reduce_bounds_, plan_root_, emit_level_;
    cl::Kernel emit_count_, emit_write_, plan_write_;  // emit_level of a level of many groups
    cl::Kernel bin_large_, bin_medium_, reduce_large_, split_large_, split_medium_;
    cl::Kernel partition_large_, partition_medium_, build_subtrees_, place_subtrees_;
    cl::Kernel finalize_leaves_;
    cl::Kernel tree_stats_;  // null without cl_khr_fp64

    // Sized for the largest frame so far (capacity_), never per level.
    int capacity_ = -1;
    int task_capacity_ = 0, group_capacity_ = 0;
    cl::Buffer bounds_partials_, root_box_, root_centroids_;
    // Ping-pong by level: triangle ids and their boxes in the same order (boxes_[p][i] is the
    // box of indices_[p][i]), so that every pass reads both in order.
    std::array<cl::Buffer, 2> indices_, boxes_, tasks_;
    cl::Buffer out_indices_, nodes_, node_aux_, decisions_, cursors_, child_centroids_;
    cl::Buffer bin_of_;     // per index position: its bins (x, y, z)
    cl::Buffer wi_counts_;  // per binning work-item: its bin counts
    cl::Buffer stage_tasks_, groups_, reduce_map_;
    cl::Buffer emit_partials_, plan_partials_;  // per plan group: its emit and plan counts
    cl::Buffer subtrees_, subtree_nodes_, scratch_nodes_;  // the small stage: record, nodes
    cl::Buffer sah_partials_, count_partials_;             // tree_stats, one record per group

    DeviceBvh last_;          // the last build's tree (the buffers above)
    int last_max_depth_ = 0;  // its deepest leaf (totals_)
    cl::Buffer partials_, partial_ids_, reduced_, reduced_ids_, first_bad_;
    // Ping-pong by level: level L's counts in counters_[L & 1], which its planning reads, and
    // the next level's, which it writes, in the other; read by the host on the readback queue
    // (one level behind with overlap_levels).
    std::array<cl::Buffer, 2> counters_;
    std::array<LevelCounters, 2> counts_read_{};  // the reads' destinations, by level parity
    cl::Buffer totals_;                           // BuildTotals, read once at the end

    std::vector<Launch> launches_;
    std::vector<LevelCounters> levels_;
};

}  // namespace reel
