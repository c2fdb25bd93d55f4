#include "bvh/device_bvh.h"

namespace reel {

Bvh download(ClContext& cl, const DeviceBvh& bvh, BvhParts parts) {
    Bvh host;
    host.nodes.resize(static_cast<std::size_t>(bvh.node_count));
    if (bvh.node_count > 0)
        check_cl(cl.queue().enqueueReadBuffer(
                     bvh.nodes, CL_TRUE, 0, host.nodes.size() * sizeof(BvhNode), host.nodes.data()),
                 "clEnqueueReadBuffer(bvh nodes)");
    if (parts == BvhParts::nodes_and_indices) {
        host.tri_indices.resize(static_cast<std::size_t>(bvh.triangles));
        if (bvh.triangles > 0)
            check_cl(cl.queue().enqueueReadBuffer(bvh.tri_indices, CL_TRUE, 0,
                                                  host.tri_indices.size() * sizeof(std::uint32_t),
                                                  host.tri_indices.data()),
                     "clEnqueueReadBuffer(bvh triangle indices)");
    }
    return host;
}

DeviceBvh upload(ClContext& cl, const Bvh& bvh, GrowingBuffer& nodes, GrowingBuffer& indices) {
    DeviceBvh d;
    d.nodes = nodes.upload(cl, bvh.nodes.data(), bvh.nodes.size() * sizeof(BvhNode), "bvh nodes");
    d.tri_indices =
        indices.upload(cl, bvh.tri_indices.data(), bvh.tri_indices.size() * sizeof(std::uint32_t),
                       "bvh triangle indices");
    d.node_count = static_cast<int>(bvh.nodes.size());
    d.triangles = static_cast<int>(bvh.tri_indices.size());
    return d;
}

}  // namespace reel
