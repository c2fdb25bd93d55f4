#include "renderer/bench/device_upload.h"

namespace reel {

DeviceTriangles upload_triangles(ClContext& cl, std::span<const Triangle> triangles) {
    DeviceTriangles d;
    d.buffer = cl.buffer(triangles.size_bytes());
    if (!triangles.empty())
        check_cl(cl.queue().enqueueWriteBuffer(d.buffer, CL_TRUE, 0, triangles.size_bytes(),
                                               triangles.data()),
                 "clEnqueueWriteBuffer(triangles)");
    d.count = static_cast<int>(triangles.size());
    d.host = triangles;
    return d;
}

}  // namespace reel
