#pragma once
// The kernels of kernels/build/gpu_builder.cl as the host binds them: one bind function per
// kernel, each passing its arguments in the kernel's order with the types it declares
// (kernels/host/kernel_args.h, checked by tests/bvh/kernel_args_test.cpp), from the stage
// buffers of bvh/gpu_build_buffers.h.

#include <array>
#include <string>

#include "bvh/gpu_build_buffers.h"
#include "bvh/gpu_launch_plan.h"
#include "bvh/gpu_launch_shape.h"
#include "kernels/host/context.h"
#include "kernels/shared/build_params.h"

namespace reel {

// What a planned launch's arguments come from besides the stage buffers: the launch shape,
// the build's parameters, the level it belongs to (the root's launches plan the root as the one
// child of a level -1 before the first, so theirs is LevelView::of(level, -1)) and the counts
// the host knows.
struct BindContext {
    const GpuBuildBuffers& buffers;
    const GpuLaunchShape& shape;
    const BuildParams& params;
    LevelView level;
    const cl::Buffer* triangles;  // the build's input (prim_bounds), and how many
    int triangle_count;
    int subtrees, level_nodes;  // what the last level counted (the final launches)
};

class GpuBuildKernels {
  public:
    GpuBuildKernels(ClContext& cl, const std::string& defines);

    cl::Kernel& operator[](GpuKernel k) { return kernels_[static_cast<int>(k)]; }

    // Binds `launch`'s kernel for the stage and level it is planned for.
    void bind(const PlannedLaunch& launch, const BindContext& c);

  private:
    // Step 0, over `n` triangles in `triangles`, per_group a bounds group.
    void bind_prim_bounds(const cl::Buffer& triangles, int n, int per_group,
                          const GpuBuildBuffers& b);
    void bind_reduce_bounds(int groups, const GpuBuildBuffers& b);
    // The root's task (or subtree) into level 0's tasks; its counts where level 1's go.
    void bind_plan_root(int n, const BuildParams& params, const GpuBuildBuffers& b);

    // The kernels of one level, reading and writing through `lv`.
    void bind_bin(GpuKernel k, const LevelView& lv, const BuildParams& params,
                  const GpuBuildBuffers& b);
    void bind_reduce_large(const LevelView& lv, const BuildParams& params,
                           const GpuBuildBuffers& b);
    void bind_split(GpuKernel k, const LevelView& lv, const BuildParams& params,
                    const GpuBuildBuffers& b);
    void bind_partition(GpuKernel k, const LevelView& lv, const BuildParams& params,
                        const GpuBuildBuffers& b);
    void bind_emit_level(const LevelView& lv, const BuildParams& params, const GpuBuildBuffers& b);
    void bind_emit_count(const LevelView& lv, const BuildParams& params, const GpuBuildBuffers& b);
    void bind_emit_write(const LevelView& lv, const BuildParams& params, const GpuBuildBuffers& b);
    // Plans the children in `next_tasks` that the emission counted; from the counts in
    // `counts`, the next level's into `next_counts`.
    void bind_plan_write(const cl::Buffer& counts, const cl::Buffer& next_counts,
                         const cl::Buffer& next_tasks, const BuildParams& params,
                         const GpuBuildBuffers& b);

    // After the last level: `subtrees` records, the levels' `level_nodes` nodes.
    void bind_build_subtrees(int subtrees, const BuildParams& params, const GpuBuildBuffers& b);
    void bind_place_subtrees(int subtrees, int level_nodes, const GpuBuildBuffers& b);
    void bind_finalize_leaves(int level_nodes, const GpuBuildBuffers& b);

  private:
    ClContext& cl_;
    std::array<cl::Kernel, kGpuKernelCount> kernels_;
};

}  // namespace reel
