#include "renderer/bench/device_upload.h"

namespace reel {

cl::Buffer upload_bytes(ClContext& cl, const void* data, std::size_t bytes, const char* what) {
    cl::Buffer buffer = cl.buffer(bytes);
    if (bytes > 0)
        check_cl(cl.queue().enqueueWriteBuffer(buffer, CL_TRUE, 0, bytes, data),
                 std::string("clEnqueueWriteBuffer(") + what + ")");
    return buffer;
}

DeviceBvh upload_bvh(ClContext& cl, const Bvh& bvh, int triangles) {
    DeviceBvh d;
    d.nodes = upload_bytes(cl, bvh.nodes.data(), bvh.nodes.size() * sizeof(BvhNode), "bvh nodes");
    d.tri_indices = upload_bytes(cl, bvh.tri_indices.data(),
                                 bvh.tri_indices.size() * sizeof(std::uint32_t), "bvh indices");
    d.node_count = static_cast<int>(bvh.nodes.size());
    d.triangles = triangles;
    return d;
}

}  // namespace reel
