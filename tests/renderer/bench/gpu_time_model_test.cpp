// The GPU time model of gpu_time_model.h, term by term on levels made by hand: the work-groups
// recounted for the GPU shape and the bytes they move, memory at the efficient bandwidth and
// the SMs a level fills, a launch latency per kernel (levels after the first launched for the
// bounds the level above gives), the planning groups' passes over the tasks, a host sync after
// the root and at the end, a subtree per level with small tasks.

#include "renderer/bench/gpu_time_model.h"

#include <gtest/gtest.h>

#include "tests/renderer/bench/simple_gpu.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

// What every build launches besides its levels (bvh/gpu_launch_plan.h): prim_bounds,
// reduce_bounds, plan_root and the root's plan_write, then finalize_leaves.
constexpr int kFixedLaunches = 5;

using test::simple_gpu;

// One large task of 1M triangles, as PoCL's shape counted it (62 groups of 16384).
LevelWork one_large_level() {
    LevelWork l;
    l.triangles = 1000000;
    l.tasks = l.large_tasks = 1;
    l.large_groups = 62;
    l.reduce_groups = 1;
    return l;
}

TEST(GpuTimeModel, WorkGroupsAreRecountedForTheGpuShape) {
    const std::vector<LevelWork> measured = {one_large_level()};
    const std::vector<LevelWork> gpu = gpu_level_work(measured);
    EXPECT_EQ(gpu[0].large_groups, 1954);  // ceil(1e6 / 512)
    EXPECT_EQ(gpu[0].reduce_groups, 31);   // ceil(1954 / 64)
    EXPECT_EQ(gpu[0].medium_groups, 0);
    EXPECT_EQ(gpu[0].triangles, 1000000);
}

TEST(GpuTimeModel, AFullLevelMovesItsBytesAtTheBandwidth) {
    const std::vector<LevelWork> levels = {one_large_level()};
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, 1000000, 1, {});
    const BuildTraffic traffic =
        estimate_build_traffic(1000000, 1, gpu_level_work(levels), BuildSettings{}, true);
    EXPECT_DOUBLE_EQ(p.bytes, traffic.total_bytes);
    EXPECT_NEAR(p.memory_ms, traffic.total_bytes / 1e9, 1e-12);  // 1954 groups fill 100 SMs
    EXPECT_EQ(p.launches, kFixedLaunches + 4 + 1);               // large stage, emission
    EXPECT_DOUBLE_EQ(p.launch_ms, (kFixedLaunches + 4 + 1) * 4e-3);
    // one planning group: 5 passes, then 1954 group-map entries over its 256 work-items
    EXPECT_DOUBLE_EQ(p.planning_ms, (5 + 8) * 0.5e-3);
    EXPECT_DOUBLE_EQ(p.sync_ms, 2 * 10e-3);  // after the root, at the end
    EXPECT_DOUBLE_EQ(p.subtree_ms, 0);
    EXPECT_EQ(p.levels, 1);
}

TEST(GpuTimeModel, AFewGroupsDrawOnlyTheirShareOfTheBandwidth) {
    LevelWork l;
    l.triangles = 5 * 512;  // 5 medium groups of 100 SMs: a twentieth of the bandwidth
    l.tasks = l.medium_tasks = 5;
    const std::vector<LevelWork> levels = {l};
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, 5 * 512, 1, {});
    const BuildTraffic t = estimate_build_traffic(5 * 512, 1, gpu_level_work(levels), {}, true);
    EXPECT_NEAR(p.memory_ms, (t.bounds_bytes + t.finalize_bytes) / 1e9 + t.level_bytes[0] / 5e7,
                1e-12);
    EXPECT_EQ(p.launches,
              kFixedLaunches + 1 + 1);  // one group per medium task: bin_medium finishes them
}

TEST(GpuTimeModel, MediumTasksOfSeveralGroupsTakeSplitAndPartition) {
    LevelWork l;
    l.triangles = 5 * 2048;  // 4 groups of 512 per task
    l.tasks = l.medium_tasks = 5;
    const std::vector<LevelWork> levels = {l};
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, l.triangles, 1, {});
    EXPECT_EQ(p.launches, kFixedLaunches + 3 + 1);
}

// 25600 tasks take 100 planning groups of 256 (three launches): one task and one group-map
// entry per work-item, so the planning does not grow with the level, only the launches.
TEST(GpuTimeModel, PlanningSpreadsALevelOverGroups) {
    LevelWork l;
    l.triangles = 25600 * 100;
    l.tasks = l.medium_tasks = 25600;
    const std::vector<LevelWork> levels = {l};
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, l.triangles, 1, {});
    EXPECT_DOUBLE_EQ(p.planning_ms, (8 + 1) * 0.5e-3);
    EXPECT_EQ(p.launches,
              kFixedLaunches + 1 + 3);  // a group per medium task; three planning launches
    l.tasks = l.medium_tasks = 256;     // one group: emit_level alone
    const std::vector<LevelWork> one_group = {l};
    const GpuBuildPrediction q = predict_gpu_build(simple_gpu(), one_group, l.triangles, 1, {});
    EXPECT_DOUBLE_EQ(q.planning_ms, (5 + 20) * 0.5e-3);  // 5000 medium groups over 256
    EXPECT_EQ(q.launches, kFixedLaunches + 3 + 1);
}

TEST(GpuTimeModel, ASubtreeLevelWaitsForTheLargestSubtree) {
    LevelWork l;
    l.triangles = l.small_triangles = 1000;
    l.tasks = l.small_tasks = 10;
    const std::vector<LevelWork> levels = {one_large_level(), l};
    BuildSettings settings;
    settings.small_threshold = 257;  // the largest small task: 256 triangles, log2(64) = 6
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, 1000000, 1, settings);
    EXPECT_DOUBLE_EQ(p.subtree_ms, 256 * 6 * 20e-6);
    // The subtree level is queued while the large level runs, for what that level's one large
    // task may have below it: a large stage, a medium one of several groups a task, subtrees
    // and one planning group (4 + 3 + 1 + 1); the subtrees are placed once at the end.
    EXPECT_EQ(p.launches, kFixedLaunches + 5 + 9 + 1);
    EXPECT_DOUBLE_EQ(p.sync_ms, 2 * 10e-3);  // the levels' reads hidden behind them
}

TEST(GpuTimeModel, GpusAreKnownByName) {
    EXPECT_EQ(gpu_spec("h100-sxm").bandwidth_gb_s, 3350);
    EXPECT_EQ(gpu_spec("h100-sxm").sms, 132);
    EXPECT_EQ(test::error_text([] { gpu_spec("rtx"); }),
              "--gpu-model: unknown GPU 'rtx' (known: h100-sxm, h100-pcie, h200, a100-sxm)");
}

}  // namespace
}  // namespace reel
