// The device builder against the binned-cpu builder (same algorithm on the host) and the
// structural validator, on PoCL in CI. Where the device divides with correct rounding the
// two must agree byte for byte; that is what these tests demand.

#include <gtest/gtest.h>

#include <cstring>

#include "bvh/binned_cpu_builder.h"
#include "bvh/gpu_builder.h"
#include "bvh/level_grid.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "kernels/host/growing_buffer.h"
#include "tests/bvh/device_builder_fixtures.h"
#include "tests/support/error_text.h"
#include "tests/support/random_triangles.h"

namespace reel {
namespace {

using test::gpu_builder;
using test::random_triangles;
using test::same_bytes;
using test::shared_context;

Triangle tri(float x, float y, float z, float s) {
    return Triangle{{x, y, z, 0}, {x + s, y, z, 0}, {x, y + s, z + 0.5f * s, 0}};
}

using test::small_slices;
using test::stage_settings;

void expect_matches_binned_cpu(const std::vector<Triangle>& tris, const BuildSettings& settings,
                               const GpuLaunchShape& shape) {
    DownloadingBuilder gpu = gpu_builder(settings, shape);
    BinnedCpuBuilder cpu(settings);
    const Bvh g = gpu.build(tris);
    const Bvh c = cpu.build(tris);
    const ValidationReport report = validate(g, tris, settings);
    EXPECT_TRUE(report.ok) << (report.errors.empty() ? "" : report.errors[0]);
    ASSERT_TRUE(shared_context().device_description().correctly_rounded_divide_sqrt);
    EXPECT_TRUE(same_bytes(g, c)) << "gpu " << g.nodes.size() << " nodes, binned-cpu "
                                  << c.nodes.size() << "; SAH " << sah_cost(g, settings) << " vs "
                                  << sah_cost(c, settings);
}

TEST(GpuBuilder, MatchesBinnedCpuOnRandomSoupThroughAllStages) {
    expect_matches_binned_cpu(random_triangles(20000, 1), stage_settings(), small_slices());
}

TEST(GpuBuilder, MatchesBinnedCpuWithDefaultShape) {
    const std::vector<Triangle> tris = random_triangles(70000, 2);
    expect_matches_binned_cpu(tris, BuildSettings{},
                              GpuLaunchShape::for_device(shared_context().device_description()));
}

TEST(GpuBuilder, MatchesBinnedCpuWithStridedLoops) {
    GpuLaunchShape shape = small_slices();
    shape.strided_loops = true;
    expect_matches_binned_cpu(random_triangles(5000, 3), stage_settings(), shape);
}

// The GPU shape (strided loops, wide groups, one bin set per group updated with local
// atomics) run on PoCL: slow there, but it must give the very same bytes.
TEST(GpuBuilder, MatchesBinnedCpuWithTheGpuShape) {
    DeviceDescription gpu_like = shared_context().device_description();
    gpu_like.is_gpu = true;
    gpu_like.is_cpu = false;
    GpuLaunchShape shape = GpuLaunchShape::for_device(gpu_like);
    ASSERT_TRUE(shape.shared_bin_atomics);
    ASSERT_TRUE(shape.strided_loops);
    expect_matches_binned_cpu(random_triangles(4000, 15), stage_settings(), shape);
    shape.tris_per_group_large = 300;
    shape.tris_per_group_medium = 100;
    shape.reduce_fanin = 4;
    shape.plan_tasks_per_group = 3;
    expect_matches_binned_cpu(random_triangles(3000, 16), stage_settings(), shape);
}

// Levels queued from the bounds of the level above (overlap_levels, the GPU default) build
// the same bytes; each level's exact counts lie within the bounds its launches had.
void expect_overlapped_levels_match(const std::vector<Triangle>& tris,
                                    const BuildSettings& settings, GpuLaunchShape shape) {
    shape.overlap_levels = true;
    DownloadingBuilder gpu = gpu_builder(settings, shape);
    const Bvh g = gpu.build(tris);
    EXPECT_TRUE(same_bytes(g, BinnedCpuBuilder(settings).build(tris)));
    EXPECT_TRUE(validate(g, tris, settings).ok);
    const std::span<const LevelCounters> levels = gpu.last_levels();
    ASSERT_GT(levels.size(), 3u);
    EXPECT_TRUE(LevelGrid::exact(levels[0]).covers(levels[0]));
    const LevelGrid::Capacities unlimited{1 << 30, 1 << 30};
    for (std::size_t k = 1; k < levels.size(); ++k) {
        SCOPED_TRACE(k);
        EXPECT_TRUE(LevelGrid::below(levels[k - 1], shape, settings, unlimited).covers(levels[k]));
    }
}

TEST(GpuLaunchShape, OverlapLevelsOverrideIsZeroOrOne) {
    EXPECT_EQ(overlap_levels_override(nullptr), std::nullopt);
    EXPECT_EQ(overlap_levels_override("0"), std::optional<bool>(false));
    EXPECT_EQ(overlap_levels_override("1"), std::optional<bool>(true));
    EXPECT_EQ(test::error_text([] { overlap_levels_override("yes"); }),
              "REEL_OVERLAP_LEVELS must be 0 or 1 (got 'yes')");
}

TEST(GpuBuilder, MatchesBinnedCpuWithOverlappedLevels) {
    expect_overlapped_levels_match(random_triangles(20000, 17), stage_settings(), small_slices());
    expect_overlapped_levels_match(
        random_triangles(40000, 18), BuildSettings{},
        GpuLaunchShape::for_device(shared_context().device_description()));
}

// A medium task spans several binning groups only where large_threshold exceeds
// tris_per_group_medium: the bound says so, and such a level launches split_medium.
TEST(LevelGrid, BoundsTheLevelBelow) {
    LevelCounters c{};
    c.tasks = 3;
    c.large_tasks = 1;
    c.medium_tasks = 2;
    c.small_tasks = 2;  // not tasks: recorded as subtrees, with no children in the level below
    c.triangles = 60000;
    c.small_triangles = 300;
    GpuLaunchShape shape;
    shape.tris_per_group_large = 1000;
    shape.tris_per_group_medium = 4000;
    shape.reduce_fanin = 8;
    BuildSettings settings;
    settings.large_threshold = 32768;
    const LevelGrid g = LevelGrid::below(c, shape, settings, {100, 1000});
    EXPECT_EQ(g.tasks, 6);
    EXPECT_EQ(g.large_tasks, 2);
    EXPECT_EQ(g.large_groups, 59 + 2);
    EXPECT_EQ(g.reduce_groups, 61 / 8 + 2);
    EXPECT_EQ(g.medium_tasks, 6);
    EXPECT_TRUE(g.medium_spans_groups);
    EXPECT_EQ(g.medium_groups, 14 + 6);
    // Clamped to the capacities, which exact counts never exceed.
    EXPECT_EQ(LevelGrid::below(c, shape, settings, {4, 10}).large_groups, 10);
    EXPECT_EQ(LevelGrid::below(c, shape, settings, {4, 10}).tasks, 4);
    shape.tris_per_group_medium = settings.large_threshold;
    EXPECT_FALSE(LevelGrid::below(c, shape, settings, {100, 1000}).medium_spans_groups);
    // Only large and medium tasks have children.
    c.large_tasks = c.medium_tasks = 0;
    EXPECT_EQ(LevelGrid::below(c, shape, settings, {100, 1000}).tasks, 0);
}

// A small-stage work-item keeps a row of 3 * subtree_bins_max() bins in local memory: with the
// defaults (nodes under 256 triangles, at most 16 bins) 32 of them would need 72 KiB, so a
// GPU of 48 KiB takes groups of 16.
TEST(GpuLaunchShape, SubtreeRowsFitTheDevicesLocalMemory) {
    const BuildSettings defaults;
    EXPECT_EQ(defaults.subtree_bins_max(), 16);
    BuildSettings big = defaults;
    big.small_threshold = 4096;  // above top_bins_threshold: the top bins too
    big.top_bins_threshold = 1000;
    EXPECT_EQ(big.subtree_bins_max(), 64);
    BuildSettings few = defaults;
    few.small_threshold = 40;  // 4 + 39 / 12 = 7 bins
    EXPECT_EQ(few.subtree_bins_max(), 7);
    DeviceDescription gpu;
    gpu.is_gpu = true;
    gpu.local_mem_bytes = 48 * 1024;
    const GpuLaunchShape shape = GpuLaunchShape::for_device(gpu, 64, defaults.subtree_bins_max());
    EXPECT_EQ(shape.wg_small, 16);
    EXPECT_LE(shape.wg_small * 3 * 16 * 48 + 4096, gpu.local_mem_bytes);
    EXPECT_EQ(GpuLaunchShape::for_device(gpu, 64, 4).wg_small, 32);
}

// A planning group keeps 24 bytes per task of local scratch (kernels/build/plan.h): a CPU
// device with less local memory than PoCL's plans in smaller groups, never below one task per
// work-item.
TEST(GpuLaunchShape, PlanningGroupsFitTheDevicesLocalMemory) {
    DeviceDescription cpu;
    cpu.is_cpu = true;
    cpu.compute_units = 2;
    cpu.local_mem_bytes = 512 * 1024;
    EXPECT_EQ(GpuLaunchShape::for_device(cpu).plan_tasks_per_group, 4096);
    cpu.local_mem_bytes = 32 * 1024;
    const GpuLaunchShape small = GpuLaunchShape::for_device(cpu);
    EXPECT_EQ(small.plan_tasks_per_group, 1024);
    EXPECT_LE(24 * small.plan_tasks_per_group + 32 * small.wg_plan + 4096, 32 * 1024);
    cpu.local_mem_bytes = 1024;
    EXPECT_EQ(GpuLaunchShape::for_device(cpu).plan_tasks_per_group,
              GpuLaunchShape::for_device(cpu).wg_plan);
}

TEST(GpuBuilder, SameInputGivesByteIdenticalBvh) {
    const std::vector<Triangle> tris = random_triangles(30000, 4);
    DownloadingBuilder gpu = gpu_builder(stage_settings(), small_slices());
    const Bvh a = gpu.build(tris);
    const Bvh b = gpu.build(tris);
    EXPECT_TRUE(same_bytes(a, b));
}

TEST(GpuBuilder, TinyInputs) {
    for (int n : {1, 2, 3, 4, 5, 17}) {
        SCOPED_TRACE(n);
        expect_matches_binned_cpu(random_triangles(n, 10 + n), BuildSettings{}, small_slices());
    }
}

// Under small_threshold the root is a small node: the whole tree is one subtree, built with no
// level at all by one work-item (kernels/shared/subtree.h), numbered depth-first with the left
// child first, so a walk in that order meets the inner nodes' pairs in increasing order.
TEST(GpuBuilder, SmallInputIsOneSubtreeNumberedDepthFirst) {
    const BuildSettings settings;
    const std::vector<Triangle> tris = random_triangles(settings.small_threshold - 1, 31);
    DownloadingBuilder gpu = gpu_builder(settings);
    const Bvh bvh = gpu.build(tris);
    EXPECT_EQ(gpu.last_timings().levels, 0);
    EXPECT_TRUE(validate(bvh, tris, settings).ok);
    EXPECT_GT(test::expect_numbered_depth_first(bvh), 10);
}

// A node under small_threshold is recorded as a subtree by the emission that makes it and never
// becomes a task: every level has tasks but a last one of small nodes alone, only the levels
// with tasks are run, and the records are the levels' small nodes, all of them.
TEST(GpuBuilder, SmallNodesAreSubtreesNotTasks) {
    const BuildSettings settings = stage_settings();
    const std::vector<Triangle> tris = random_triangles(20000, 41);
    DownloadingBuilder gpu = gpu_builder(settings, small_slices());
    const Bvh bvh = gpu.build(tris);
    ASSERT_TRUE(validate(bvh, tris, settings).ok);
    const std::span<const LevelCounters> levels = gpu.last_levels();
    ASSERT_GT(levels.size(), 3u);
    int small = 0, run = 0;
    long long small_triangles = 0;
    for (std::size_t k = 0; k < levels.size(); ++k) {
        SCOPED_TRACE(k);
        const LevelCounters& c = levels[k];
        EXPECT_EQ(c.tasks, c.large_tasks + c.medium_tasks);
        if (k + 1 < levels.size()) {
            EXPECT_GT(c.tasks, 0);
        }
        small += c.small_tasks;
        small_triangles += c.small_triangles;
        run += c.tasks > 0 ? 1 : 0;
    }
    EXPECT_GT(small, 0);
    EXPECT_EQ(levels.back().subtrees, small);
    EXPECT_EQ(gpu.last_timings().levels, run);
    EXPECT_LE(small_triangles, static_cast<long long>(tris.size()));  // each in one small node
}

TEST(GpuBuilder, TreeStatisticsOnTheDeviceMatchTheHost) {
    auto expect_match = [](const std::vector<Triangle>& tris, const BuildSettings& settings,
                           const char* name) {
        SCOPED_TRACE(name);
        GpuBuilder gpu(shared_context(), settings);
        test::expect_device_stats_match(gpu, tris, settings);
    };
    expect_match(random_triangles(20000, 41), stage_settings(), "all stages");
    expect_match(random_triangles(300, 42), BuildSettings{}, "one medium split");
    expect_match(random_triangles(1, 43), BuildSettings{}, "a leaf root");
    // Every triangle on one point: a zero root area, ratios taken as 1; deep index splits.
    expect_match(std::vector<Triangle>(3000, tri(1, 2, 3, 0)), BuildSettings{}, "one point");
}

TEST(GpuBuilder, EmptyInputGivesEmptyBvh) {
    DownloadingBuilder gpu = gpu_builder(BuildSettings{});
    const Bvh b = gpu.build({});
    EXPECT_TRUE(b.nodes.empty());
    EXPECT_TRUE(b.tri_indices.empty());
}

TEST(GpuBuilder, AllTrianglesIdenticalSplitByIdMedian) {
    const std::vector<Triangle> tris(3000, tri(1, 2, 3, 0.5f));
    expect_matches_binned_cpu(tris, stage_settings(), small_slices());
    DownloadingBuilder gpu = gpu_builder(BuildSettings{});
    const ValidationReport r = validate(gpu.build(tris), tris, BuildSettings{});
    EXPECT_TRUE(r.ok);
    EXPECT_LE(r.max_leaf_tris, BuildSettings{}.max_leaf_size);
    EXPECT_LE(r.max_depth, 12);  // id halving: about log2(3000 / 16) levels
}

TEST(GpuBuilder, AllCentroidsEqualButBoxesDiffer) {
    std::vector<Triangle> tris;
    for (int i = 1; i <= 500; ++i) {
        const float s = 0.01f * i;
        tris.push_back(Triangle{{-s, -s, 0, 0}, {s, s, 0, 0}, {s, -s, 0, 0}});
    }
    expect_matches_binned_cpu(tris, stage_settings(), small_slices());
}

TEST(GpuBuilder, EveryTriangleOnOnePoint) {
    const std::vector<Triangle> tris(1000, Triangle{{5, 5, 5, 0}, {5, 5, 5, 0}, {5, 5, 5, 0}});
    expect_matches_binned_cpu(tris, stage_settings(), small_slices());
}

TEST(GpuBuilder, FlatAxisAndExtremeScales) {
    std::vector<Triangle> flat = random_triangles(3000, 5);
    for (auto& t : flat) t.v0.z = t.v1.z = t.v2.z = 0.0f;
    expect_matches_binned_cpu(flat, stage_settings(), small_slices());
    expect_matches_binned_cpu(random_triangles(3000, 6, 1e7f, 1e3f), stage_settings(),
                              small_slices());
    expect_matches_binned_cpu(random_triangles(3000, 7, 1e-7f, 1e-9f), stage_settings(),
                              small_slices());
    std::vector<Triangle> mixed = random_triangles(1500, 8, 1e7f, 1e5f);
    const std::vector<Triangle> small = random_triangles(1500, 9, 1e-7f, 1e-8f);
    mixed.insert(mixed.end(), small.begin(), small.end());
    expect_matches_binned_cpu(mixed, stage_settings(), small_slices());
}

TEST(GpuBuilder, StageBoundaryCounts) {
    const BuildSettings defaults;
    for (int n : {255, 256, 257, 32767, 32768, 32769}) {
        SCOPED_TRACE(n);
        expect_matches_binned_cpu(
            random_triangles(n, 100 + n), defaults,
            GpuLaunchShape::for_device(shared_context().device_description()));
    }
}

TEST(GpuBuilder, RejectsNonFiniteVertices) {
    std::vector<Triangle> tris = random_triangles(1000, 11);
    tris[613].v2.x = std::numeric_limits<float>::quiet_NaN();
    DownloadingBuilder gpu = gpu_builder(BuildSettings{});
    const std::string e = test::error_text([&] { gpu.build(tris); });
    EXPECT_NE(e.find("triangle 613"), std::string::npos) << e;
}

TEST(GpuBuilder, ReportsStageTimingsAndLaunches) {
    DownloadingBuilder gpu = gpu_builder(stage_settings(), small_slices());
    gpu.build(random_triangles(20000, 12));
    const BuildTimings& t = gpu.last_timings();
    EXPECT_GT(t.large_ms, 0.0);
    EXPECT_GT(t.medium_ms, 0.0);
    EXPECT_GT(t.small_ms, 0.0);
    EXPECT_GT(t.bin_ms + t.split_ms + t.partition_ms, 0.0);
    EXPECT_GT(t.levels, 5);
    EXPECT_GT(t.launches, 3 * t.levels);
}

TEST(GpuBuilder, BuffersAreReusedAcrossSizes) {
    DownloadingBuilder gpu = gpu_builder(stage_settings(), small_slices());
    const std::vector<Triangle> big = random_triangles(8000, 13), small = random_triangles(700, 14);
    BinnedCpuBuilder cpu(stage_settings());
    EXPECT_TRUE(same_bytes(gpu.build(big), cpu.build(big)));
    EXPECT_TRUE(same_bytes(gpu.build(small), cpu.build(small)));
    EXPECT_TRUE(same_bytes(gpu.build(big), cpu.build(big)));
}

}  // namespace
}  // namespace reel
