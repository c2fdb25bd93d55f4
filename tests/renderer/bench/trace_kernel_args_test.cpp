// Every kernel a frame runs besides the builder's, against what the host binds to it
// (kernels/host/kernel_args.h; tests/bvh/kernel_args_test.cpp has the builder's): with every
// program compiled with -cl-kernel-arg-info (KernelArgChecks::on), a textured frame traced
// with its 8-wide layout and ray counts, the bench's primary cast, and a skinned rig posed on
// the device, and the device-limits probe (renderer/bench/device_limits.cpp); every bind is
// checked, and every kernel of every program built must have been bound, the builder's aside.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "bvh/gpu_builder.h"
#include "bvh/gpu_launch_plan.h"
#include "kernels/host/kernel_args.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/primary_cast.h"
#include "renderer/trace/device_rig.h"
#include "renderer/trace/tracer.h"
#include "sequences/gltf_sequence.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

TEST(TraceKernelArgs, EveryFrameKernelIsBoundAsItIsDeclared) {
    ClContext cl({}, KernelArgChecks::on);
    test::TestScene t = test::mirror_scene();  // textures, normals, UVs, mirrors
    t.settings.width = 16;
    t.settings.height = 12;
    t.settings.spp = 1;
    const std::vector<Triangle>& tris = t.scene.triangles;
    cl::Buffer triangles = cl.buffer(tris.size() * sizeof(Triangle));
    check_cl(cl.queue().enqueueWriteBuffer(triangles, CL_TRUE, 0, tris.size() * sizeof(Triangle),
                                           tris.data()),
             "clEnqueueWriteBuffer(triangles)");
    GpuBuilder builder(cl, BuildSettings{});
    const DeviceBvh bvh = builder.build({triangles, static_cast<int>(tris.size()), {}});
    builder.last_tree_stats();
    Tracer tracer(cl);
    TraceStats stats;
    tracer.render(t.scene, triangles, bvh, t.camera, t.settings, &stats);
    PrimaryCaster caster(cl);
    caster.cast(triangles, bvh, t.camera, t.settings);

    const auto rigged =
        open_gltf_sequence(std::string(REEL_SHARED_DATA_DIR) + "/gltf/CesiumMan/CesiumMan.glb");
    ASSERT_NE(rigged->rig(), nullptr);
    DeviceRig rig(cl, *rigged->rig());
    RigPose pose;
    rigged->evaluate_posed(0.5 * rigged->duration_s(), pose);
    rig.pose(pose, nullptr);
    measure_device_limits(cl, std::size_t{1} << 16);

    const std::set<std::string> declared = cl.kernels_of_built_programs();
    for (const char* k : {"whitted", "count_rays", "collapse_plan", "collapse_emit", "cast_primary",
                          "pose_vertices", "assemble_triangles", "copy_float4", "empty"})
        EXPECT_TRUE(declared.count(k)) << k << " was not built";
    // The builder's kernels are all launched by tests/bvh/kernel_args_test.cpp; this small
    // frame launches only some of them.
    std::set<std::string> builder_kernels;
    for (int k = 0; k < kGpuKernelCount; ++k)
        builder_kernels.insert(gpu_kernel_name(static_cast<GpuKernel>(k)));
    for (const std::string& k : declared) {
        if (builder_kernels.count(k)) continue;
        EXPECT_TRUE(cl.kernels_with_checked_args().count(k)) << k << " was never bound";
    }
}

}  // namespace
}  // namespace reel
