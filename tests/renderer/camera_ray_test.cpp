// The cast's primary rays (camera_ray_span() in kernels/trace/camera_ray.h, eight pixels in
// float8 arithmetic) are the Whitted kernel's (camera_ray()), bit for bit in every Ray field:
// the cast is compared with Embree and with the Whitted kernel's coverage on the premise that
// both trace the same rays.

#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include "kernels/host/kernel_args.h"
#include "renderer/trace/scene_upload.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

// Mismatching rays over every span and sample of a width x height image at spp.
int mismatches(const Camera& camera, int width, int height, int spp) {
    static ClContext cl(DeviceType::any, KernelArgChecks::on);
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.spp = spp;
    const TraceParams params = to_trace_params(camera, settings, 0, 1);
    const int spans = (width + REEL_PIXEL_SPAN - 1) / REEL_PIXEL_SPAN * height;
    const int items = spans * params.samples_x * params.samples_y;
    cl::Kernel probe = cl.kernel("test/camera_probe.cl", "camera_probe");
    cl::Buffer out = cl.buffer(items * sizeof(cl_int));
    bind_kernel_args(cl, probe, params, global<cl_int>(out));
    launch_kernel(cl.queue(), probe, items, 1);
    std::vector<cl_int> bad(items);
    check_cl(cl.queue().enqueueReadBuffer(out, CL_TRUE, 0, items * sizeof(cl_int), bad.data()),
             "clEnqueueReadBuffer(camera probe)");
    return std::accumulate(bad.begin(), bad.end(), 0);
}

Camera camera(glm::vec3 position, glm::vec3 look_at, float fov_y) {
    Camera c;
    c.position = position;
    c.look_at = look_at;
    c.fov_y = fov_y;
    return c;
}

TEST(CameraRaySpan, MatchesCameraRayBitForBit) {
    // Oblique, along an axis (zero direction components: infinite inverses, the Woop axis
    // ties) and looking down -z and -x (the permutation's swap), at widths that leave a
    // partial span, one and six samples per pixel.
    const Camera cameras[] = {camera({3.0f, 2.0f, 7.0f}, {0.1f, -0.3f, 0.2f}, 50.0f),
                              camera({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, 45.0f),
                              camera({0.0f, 0.0f, -5.0f}, {0.0f, 0.0f, 0.0f}, 30.0f),
                              camera({9.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 120.0f),
                              camera({1e5f, -2e5f, 3e4f}, {1e5f + 1.0f, -2e5f, 3e4f}, 10.0f)};
    int index = 0;
    for (const Camera& c : cameras) {
        EXPECT_EQ(mismatches(c, 37, 21, 1), 0) << "camera " << index;
        EXPECT_EQ(mismatches(c, 16, 9, 6), 0) << "camera " << index;
        ++index;
    }
}

}  // namespace
}  // namespace reel
