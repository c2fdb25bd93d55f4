// Kernels that really run on the OpenCL device (PoCL in CI), checked against the host.

#include "kernels/host/context.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "kernels/host/kernel_args.h"
#include "kernels/shared/aabb.h"
#include "kernels/shared/build_params.h"
#include "kernels/shared/build_types.h"
#include "kernels/shared/bvh_node.h"
#include "kernels/shared/wide_node.h"
#include "tests/support/random_triangles.h"

namespace reel {
namespace {

TEST(ClContext, OpensTheChosenDeviceWithAProfilingQueue) {
    ClContext cl(DeviceType::any);
    EXPECT_FALSE(cl.device_description().name.empty());
    const auto props = cl.queue().getInfo<CL_QUEUE_PROPERTIES>();
    EXPECT_TRUE(props & CL_QUEUE_PROFILING_ENABLE);
}

TEST(ClContext, SharedStructLayoutsMatchTheHost) {
    ClContext cl(DeviceType::any, KernelArgChecks::on);
    cl::Kernel probe = cl.kernel("test/layout_probe.cl", "layout_probe");
    cl::Buffer out = cl.buffer(64 * sizeof(int));
    bind_kernel_args(cl, probe, global<int>(out));
    launch_kernel(cl.queue(), probe, 1, 1);
    std::vector<int> device(64);
    check_cl(cl.queue().enqueueReadBuffer(out, CL_TRUE, 0, 64 * sizeof(int), device.data()),
             "read layout");
    const std::vector<int> host = {int(sizeof(BvhNode)),
                                   int(offsetof(BvhNode, left_or_first)),
                                   int(offsetof(BvhNode, max_x)),
                                   int(offsetof(BvhNode, count)),
                                   int(sizeof(Triangle)),
                                   int(offsetof(Triangle, v1)),
                                   int(offsetof(Triangle, v2)),
                                   int(sizeof(Aabb)),
                                   int(offsetof(Aabb, hi)),
                                   int(sizeof(BuildParams)),
                                   int(offsetof(BuildParams, k_traversal)),
                                   int(offsetof(BuildParams, small_threshold)),
                                   int(offsetof(BuildParams, top_bins_threshold)),
                                   int(sizeof(WideNode)),
                                   int(offsetof(WideNode, child)),
                                   int(offsetof(WideNode, count)),
                                   int(sizeof(Bounds6)),
                                   int(offsetof(Bounds6, hi))};
    for (std::size_t i = 0; i < host.size(); ++i) EXPECT_EQ(device[i], host[i]) << "probe " << i;
    EXPECT_EQ(device[host.size()], -1);
    EXPECT_EQ(cl.kernels_with_checked_args(), cl.kernels_of_built_programs());
}

// Runs prim_bounds + reduce_bounds; returns {boxes, root box, root centroid box, first_bad}.
struct PrimBoundsResult {
    std::vector<Aabb> boxes;
    Aabb root_box, root_centroids;
    int first_bad;
};

PrimBoundsResult run_prim_bounds(ClContext& cl, const std::vector<Triangle>& tris) {
    const int n = static_cast<int>(tris.size());
    const int groups = 7, wg = 64;  // an odd group count leaves ragged shares
    const int per_group = (n + groups - 1) / groups;
    // The builder program's launch-shape switches, with planning groups of `wg`.
    const std::string defines =
        "-D REEL_BINS_MAX=16 -D REEL_WG_LM=64 -D REEL_WG_SMALL=64 -D REEL_TPG_LARGE=4096"
        " -D REEL_TPG_MEDIUM=1024 -D REEL_REDUCE_FANIN=8 -D REEL_PLAN_TASKS=256"
        " -D REEL_WG_PLAN=" +
        std::to_string(wg);
    cl::Kernel bounds = cl.kernel("build/gpu_builder.cl", "prim_bounds", defines);
    cl::Kernel reduce = cl.kernel("build/gpu_builder.cl", "reduce_bounds", defines);
    cl::Buffer tri_buf = cl.buffer(n * sizeof(Triangle));
    cl::Buffer box_buf = cl.buffer(n * sizeof(Aabb));
    cl::Buffer index_buf = cl.buffer(n * sizeof(int));
    cl::Buffer partial_buf = cl.buffer(groups * 48);
    cl::Buffer root_buf = cl.buffer(2 * sizeof(Aabb));
    cl::Buffer cent_buf = cl.buffer(sizeof(Aabb));
    cl::Buffer bad_buf = cl.buffer(sizeof(int));
    auto& q = cl.queue();
    check_cl(q.enqueueWriteBuffer(tri_buf, CL_FALSE, 0, n * sizeof(Triangle), tris.data()), "w");
    check_cl(q.enqueueFillBuffer(bad_buf, n, 0, sizeof(int)), "fill");
    bind_kernel_args(cl, bounds, global<const Triangle>(tri_buf), n, per_group,
                     global<Aabb>(box_buf), global<int>(index_buf), global<Bounds6>(partial_buf),
                     global<int>(bad_buf));
    launch_kernel(q, bounds, std::size_t(groups) * wg, wg);
    bind_kernel_args(cl, reduce, global<const Bounds6>(partial_buf), groups, global<Aabb>(root_buf),
                     global<Aabb>(cent_buf));
    launch_kernel(q, reduce, wg, wg);
    PrimBoundsResult r;
    r.boxes.resize(n);
    check_cl(q.enqueueReadBuffer(box_buf, CL_TRUE, 0, n * sizeof(Aabb), r.boxes.data()), "r");
    check_cl(q.enqueueReadBuffer(root_buf, CL_TRUE, 0, sizeof(Aabb), &r.root_box), "r");
    check_cl(q.enqueueReadBuffer(cent_buf, CL_TRUE, 0, sizeof(Aabb), &r.root_centroids), "r");
    check_cl(q.enqueueReadBuffer(bad_buf, CL_TRUE, 0, sizeof(int), &r.first_bad), "r");
    return r;
}

bool same_box(const Aabb& a, const Aabb& b) {
    return a.lo.x == b.lo.x && a.lo.y == b.lo.y && a.lo.z == b.lo.z && a.hi.x == b.hi.x &&
           a.hi.y == b.hi.y && a.hi.z == b.hi.z;
}

TEST(PrimBoundsKernel, MatchesHostBoxesAndRootBoundsExactly) {
    ClContext cl(DeviceType::any, KernelArgChecks::on);
    const std::vector<Triangle> tris = test::random_triangles(10007, 1);
    const PrimBoundsResult r = run_prim_bounds(cl, tris);
    Aabb root{{INFINITY, INFINITY, INFINITY, 0}, {-INFINITY, -INFINITY, -INFINITY, 0}};
    Aabb cent = root;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const Aabb b = triangle_bounds(tris[i]);
        ASSERT_TRUE(same_box(r.boxes[i], b)) << "triangle " << i;
        const f32x4 c = aabb_centroid(b);
        root.lo = {fmin(root.lo.x, b.lo.x), fmin(root.lo.y, b.lo.y), fmin(root.lo.z, b.lo.z), 0};
        root.hi = {fmax(root.hi.x, b.hi.x), fmax(root.hi.y, b.hi.y), fmax(root.hi.z, b.hi.z), 0};
        cent.lo = {fmin(cent.lo.x, c.x), fmin(cent.lo.y, c.y), fmin(cent.lo.z, c.z), 0};
        cent.hi = {fmax(cent.hi.x, c.x), fmax(cent.hi.y, c.y), fmax(cent.hi.z, c.z), 0};
    }
    EXPECT_TRUE(same_box(r.root_box, root));
    EXPECT_TRUE(same_box(r.root_centroids, cent));
    EXPECT_EQ(r.first_bad, 10007);
}

TEST(PrimBoundsKernel, ReportsTheFirstNonFiniteTriangle) {
    ClContext cl(DeviceType::any, KernelArgChecks::on);
    std::vector<Triangle> tris = test::random_triangles(500, 2);
    tris[321].v1.y = NAN;
    tris[77].v2.z = INFINITY;
    EXPECT_EQ(run_prim_bounds(cl, tris).first_bad, 77);
}

TEST(PrimBoundsKernel, NegativeZeroBecomesPositiveZero) {
    ClContext cl(DeviceType::any, KernelArgChecks::on);
    std::vector<Triangle> tris(1);
    tris[0].v0 = {-0.0f, -0.0f, -0.0f, 0};
    tris[0].v1 = {-0.0f, 1.0f, -0.0f, 0};
    tris[0].v2 = {1.0f, -0.0f, -0.0f, 0};
    const PrimBoundsResult r = run_prim_bounds(cl, tris);
    EXPECT_FALSE(std::signbit(r.boxes[0].lo.x));
    EXPECT_FALSE(std::signbit(r.boxes[0].hi.z));
}

// What buffer() gave: its flags and, for host memory it uses, that memory's address.
struct BufferBacking {
    bool host_memory = false;
    std::uintptr_t address = 0;
};

BufferBacking backing_of(const cl::Buffer& b) {
    BufferBacking k;
    k.host_memory = (b.getInfo<CL_MEM_FLAGS>() & CL_MEM_USE_HOST_PTR) != 0;
    k.address = reinterpret_cast<std::uintptr_t>(b.getInfo<CL_MEM_HOST_PTR>());
    return k;
}

// Bytes through the device and back: written, copied on the device into a second buffer of the
// other kind (small, runtime-allocated), read back.
void expect_round_trip(ClContext& cl, cl::Buffer& big, std::size_t bytes) {
    std::vector<unsigned char> pattern(bytes), back(bytes, 0);
    for (std::size_t i = 0; i < bytes; ++i) pattern[i] = static_cast<unsigned char>(i * 131 + 7);
    cl::Buffer small = cl.buffer(4096);
    auto& q = cl.queue();
    ASSERT_EQ(q.enqueueWriteBuffer(big, CL_TRUE, 0, bytes, pattern.data()), CL_SUCCESS);
    ASSERT_EQ(q.enqueueCopyBuffer(big, small, bytes - 4096, 0, 4096), CL_SUCCESS);
    ASSERT_EQ(q.enqueueCopyBuffer(small, big, 0, 0, 4096), CL_SUCCESS);
    ASSERT_EQ(q.enqueueReadBuffer(big, CL_TRUE, 0, bytes, back.data()), CL_SUCCESS);
    EXPECT_EQ(0, std::memcmp(back.data(), pattern.data() + bytes - 4096, 4096));
    EXPECT_EQ(0, std::memcmp(back.data() + 4096, pattern.data() + 4096, bytes - 4096));
}

TEST(ClContext, BigBuffersOnCpuDevicesLiveInHugePageAlignedHostMemory) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    unsetenv("REEL_HUGE_PAGES");
    ClContext cl(DeviceType::any);
    const bool cpu = cl.device_description().is_cpu;
    cl::Buffer big = cl.buffer(3 * kHuge + 12);  // not a multiple of the page
    const BufferBacking b = backing_of(big);
    EXPECT_EQ(b.host_memory, cpu);
    if (cpu) {
        EXPECT_EQ(b.address % kHuge, 0u) << std::hex << b.address;
    }
    EXPECT_EQ(big.getInfo<CL_MEM_SIZE>(), 3 * kHuge + 12);  // the size asked for, not rounded
    EXPECT_FALSE(backing_of(cl.buffer(kHuge - 1)).host_memory);
    expect_round_trip(cl, big, 3 * kHuge + 12);

    setenv("REEL_HUGE_PAGES", "0", 1);
    ClContext plain(DeviceType::any);
    unsetenv("REEL_HUGE_PAGES");
    cl::Buffer runtime_owned = plain.buffer(3 * kHuge);
    EXPECT_FALSE(backing_of(runtime_owned).host_memory);
    expect_round_trip(plain, runtime_owned, 3 * kHuge);
}

TEST(ClContext, BrokenKernelThrowsWithTheCompilerLog) {
    const auto dir = std::filesystem::temp_directory_path() / "reel-broken-kernel-test";
    std::filesystem::create_directories(dir / "build");
    std::ofstream(dir / "build" / "broken.cl")
        << "__kernel void broken(__global int* x) { x[0] = undeclared_name + ; }\n";
    setenv("REEL_KERNEL_DIR", dir.c_str(), 1);
    ClContext cl(DeviceType::any);
    try {
        cl.kernel("build/broken.cl", "broken");
        unsetenv("REEL_KERNEL_DIR");
        FAIL() << "expected a build error";
    } catch (const ClBuildError& e) {
        unsetenv("REEL_KERNEL_DIR");
        const std::string what = e.what();
        EXPECT_NE(what.find("build/broken.cl"), std::string::npos) << what;
        EXPECT_NE(what.find("undeclared_name"), std::string::npos) << what;  // the log itself
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace reel
