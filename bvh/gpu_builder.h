#pragma once
// The device builder: Sopin, Bogolepov and Ulyanov's GPU SAH BVH construction (GraphiCon
// 2011) on OpenCL. A task queue processed a whole level per launch, 3 x `bins` bins over
// centroid bounds, large/medium/small stages, split search and partition on the device.
// Per level the host launches kernels and reads back one LevelCounters record; no triangle
// data crosses to the host. See kernels/build/ for the kernels, bvh/gpu_launch_plan.h for what
// each build launches and bvh/gpu_build_kernels.h for how each kernel is bound.

#include <array>
#include <vector>

#include "bvh/builder.h"
#include "bvh/device_tree_stats.h"
#include "bvh/gpu_build_buffers.h"
#include "bvh/gpu_build_kernels.h"
#include "bvh/gpu_launch_plan.h"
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
    struct Launch {
        cl::Event event;
        BuildStage stage;
        LaunchKind kind;
    };

    void reserve(int n);
    // Queues the read of level `level`'s counts into counts_read_[level & 1].
    cl::Event read_counters(int level);
    // Throws if the level's planning overflowed, after the launches queued behind it ran.
    void check_status(const LevelCounters& c, int level);
    // Waits for both queues: before a throw leaves launches or reads in flight on the buffers.
    void finish_queues();
    void launch(const PlannedLaunch& planned);
    // Binds (GpuBuildKernels::bind) and queues every launch of `plan`.
    void launch_all(const std::vector<PlannedLaunch>& plan, const BindContext& c);
    // The launches of root_launches(), level_launches() and final_launches()
    // (bvh/gpu_launch_plan.h); `level` is the last level's, whose counts `last` are.
    void launch_root(const cl::Buffer& triangles, int n, const BuildParams& params);
    void launch_level(int level, const LevelGrid& grid, const BuildParams& params);
    void launch_final(int level, const LevelCounters& last, const BuildParams& params);
    // Builds over n > 0 triangles; the levels' counts and the build totals land in levels_
    // and the return value.
    DeviceBvh build_levels(const cl::Buffer& triangles, int n);
    void collect_timings();

    ClContext& cl_;
    BuildSettings settings_;
    GpuLaunchShape shape_;
    GpuBuildKernels kernels_;
    DeviceTreeStats stats_;

    // Sized for the largest frame so far, never per level.
    GpuBuildBuffers buffers_;
    DeviceBvh last_;          // the last build's tree (buffers_.tree)
    int last_max_depth_ = 0;  // its deepest leaf (BuildTotals)
    // The host's copies of the two levels' counts the readback queue reads, by level parity
    // (one level behind with overlap_levels).
    std::array<LevelCounters, 2> counts_read_{};

    std::vector<Launch> launches_;
    std::vector<LevelCounters> levels_;
};

}  // namespace reel
