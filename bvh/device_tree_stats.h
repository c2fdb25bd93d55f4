#pragma once
// tree_stats() (bvh/tree_stats.h) of a tree in device buffers, for the device builders' CSV
// columns: reduced over the nodes on the device by kernels/build/tree_stats.cl where it has
// cl_khr_fp64, so that a few numbers cross instead of node_count x 32 bytes, else from the
// downloaded nodes. The kernel reduces the nodes in array order, which knows no depth: the
// builder that built the tree gives it.

#include <string>

#include "bvh/build_settings.h"
#include "bvh/device_bvh.h"
#include "bvh/tree_stats.h"
#include "kernels/host/context.h"

namespace reel {

class DeviceTreeStats {
  public:
    // `groups` groups of `work_group` work-items each, striding over their shares where the
    // builder's loops do (GPUs) rather than taking chunks.
    DeviceTreeStats(ClContext& cl, int groups, int work_group, bool strided_loops);

    // The -D switches of kernels/build/tree_stats.cl for that launch.
    static std::string defines(int work_group, bool strided_loops);

    // `max_depth` is the tree's deepest node (root = 0), as its builder counted it.
    TreeStats of(const DeviceBvh& bvh, const BuildSettings& settings, int max_depth);

  private:
    ClContext& cl_;
    int groups_, work_group_;
    cl::Kernel kernel_;  // null without cl_khr_fp64
    cl::Buffer sah_partials_, count_partials_;
};

}  // namespace reel
