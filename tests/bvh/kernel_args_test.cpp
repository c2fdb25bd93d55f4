// Every kernel of the device builder's programs against what the host binds to it: each
// program compiled with -cl-kernel-arg-info (KernelArgChecks::on), builds that launch every
// kernel, and every bind checked for each argument's type name, address space and const
// (kernels/host/kernel_args.h). A count alone could not fail: OpenCL already rejects a bad
// index.

#include "kernels/host/kernel_args.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

#include "bvh/gpu_builder.h"
#include "bvh/lbvh_builder.h"
#include "kernels/host/error.h"
#include "tests/bvh/device_builder_fixtures.h"
#include "tests/support/random_triangles.h"

namespace reel {
namespace {

ClContext& checking_context() {
    static ClContext cl({}, KernelArgChecks::on);
    return cl;
}

DeviceTriangles upload_test_triangles(ClContext& cl, cl::Buffer& buffer) {
    const std::vector<Triangle> tris = test::random_triangles(4000, 21);
    buffer = cl.buffer(tris.size() * sizeof(Triangle));
    check_cl(cl.queue().enqueueWriteBuffer(buffer, CL_TRUE, 0, tris.size() * sizeof(Triangle),
                                           tris.data()),
             "clEnqueueWriteBuffer(triangles)");
    return {buffer, static_cast<int>(tris.size()), {}};
}

void build_and_stats(ClContext& cl, const GpuLaunchShape& shape) {
    cl::Buffer buffer;
    GpuBuilder builder(cl, test::stage_settings(), shape);
    builder.build(upload_test_triangles(cl, buffer));
    builder.last_tree_stats();
}

TEST(KernelArgs, EveryBuilderKernelIsBoundAsItIsDeclared) {
    ClContext& cl = checking_context();
    const DeviceDescription& device = cl.device_description();
    // Small slices take every path: large nodes and their reduction, medium nodes of several
    // groups, many plan groups per level (emit_count, emit_write, plan_write) and one
    // (emit_level), subtrees.
    build_and_stats(cl, test::small_slices(GpuLaunchShape::for_device(device)));
    DeviceDescription gpu_like = device;  // strided loops, one shared bin row per group
    gpu_like.is_gpu = true;
    gpu_like.is_cpu = false;
    const GpuLaunchShape gpu_shape = test::small_slices(GpuLaunchShape::for_device(gpu_like));
    build_and_stats(cl, gpu_shape);
    cl::Buffer buffer;
    LbvhBuilder(cl, BuildSettings{}).build(upload_test_triangles(cl, buffer));

    // Every kernel of every program the builds compiled: gpu_builder.cl in both shapes,
    // lbvh.cl and, with cl_khr_fp64, tree_stats.cl.
    const std::set<std::string> declared = cl.kernels_of_built_programs();
    EXPECT_GE(declared.size(), 18u);
    for (const std::string& k : declared)
        EXPECT_TRUE(cl.kernels_with_checked_args().count(k)) << k << " was never bound";
}

// The check itself: a wrong type, address space, const or count names the kernel and argument.
TEST(KernelArgs, AMismatchIsAnInternalErrorNamingTheArgument) {
    ClContext& cl = checking_context();
    const GpuLaunchShape shape = GpuLaunchShape::for_device(cl.device_description());
    cl::Kernel k = cl.kernel("build/gpu_builder.cl", "reduce_bounds", shape.defines(16));
    cl::Buffer b = cl.buffer(4096);
    bind_kernel_args(cl, k, global<const Bounds6>(b), 1, global<Aabb>(b), global<Aabb>(b));
    auto message = [&](auto&&... args) {
        try {
            bind_kernel_args(cl, k, args...);
        } catch (const InternalError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(global<const Aabb>(b), 1, global<Aabb>(b), global<Aabb>(b))
                  .find("reduce_bounds argument 0 is declared __global const Bounds6*; the host "
                        "binds __global const Aabb*"),
              std::string::npos);
    EXPECT_NE(message(global<Bounds6>(b), 1, global<Aabb>(b), global<Aabb>(b)).find("argument 0"),
              std::string::npos);
    EXPECT_NE(message(global<const Bounds6>(b), 1.0f, global<Aabb>(b), global<Aabb>(b))
                  .find("argument 1 is declared __private int; the host binds __private float"),
              std::string::npos);
    EXPECT_NE(message(global<const Bounds6>(b), 1, global<Aabb>(b)).find("declares 4 arguments"),
              std::string::npos);
}

}  // namespace
}  // namespace reel
