#include "bvh/device_tree_stats.h"

#include <algorithm>
#include <vector>

#include "bvh/ceil_div.h"
#include "kernels/host/kernel_args.h"

namespace reel {

std::string DeviceTreeStats::defines(int work_group, bool strided_loops) {
    return "-D REEL_WG_STATS=" + std::to_string(work_group) +
           (strided_loops ? " -D REEL_STRIDED_LOOPS" : "");
}

DeviceTreeStats::DeviceTreeStats(ClContext& cl, int groups, int work_group, bool strided_loops)
    : cl_(cl), groups_(groups), work_group_(work_group) {
    if (!cl_.device_description().fp64) return;
    kernel_ = cl_.kernel("build/tree_stats.cl", "tree_stats", defines(work_group, strided_loops));
    sah_partials_ = cl_.buffer(groups_ * sizeof(double));
    count_partials_ = cl_.buffer(groups_ * sizeof(cl_int4));
}

TreeStats DeviceTreeStats::of(const DeviceBvh& bvh, const BuildSettings& settings, int max_depth) {
    TreeStats s;
    if (bvh.node_count == 0) return s;
    if (!kernel_()) return tree_stats(download(cl_, bvh, BvhParts::nodes), settings);
    const int per_group = static_cast<int>(ceil_div(bvh.node_count, groups_));
    bind_kernel_args(cl_, kernel_, bvh.node_count, per_group, global<const BvhNode>(bvh.nodes),
                     settings.k_traversal, settings.k_intersect, global<double>(sah_partials_),
                     global<cl_int4>(count_partials_));
    launch_kernel(cl_.queue(), kernel_, std::size_t(groups_) * work_group_, work_group_);
    std::vector<double> sah(groups_);
    std::vector<cl_int4> counts(groups_);
    auto& q = cl_.queue();
    check_cl(q.enqueueReadBuffer(sah_partials_, CL_FALSE, 0, groups_ * sizeof(double), sah.data()),
             "clEnqueueReadBuffer(tree stats)");
    check_cl(
        q.enqueueReadBuffer(count_partials_, CL_TRUE, 0, groups_ * sizeof(cl_int4), counts.data()),
        "clEnqueueReadBuffer(tree stats)");
    s.nodes = bvh.node_count;
    s.max_depth = max_depth;
    for (int g = 0; g < groups_; ++g) {  // in group order: the same bits every time
        s.sah_cost += sah[g];
        s.leaves += counts[g].s[0];
        s.triangles += counts[g].s[1];
        s.max_leaf_tris = std::max(s.max_leaf_tris, static_cast<int>(counts[g].s[2]));
    }
    s.avg_leaf_tris = s.leaves > 0 ? static_cast<double>(s.triangles) / s.leaves : 0.0;
    return s;
}

}  // namespace reel
