// The GPU time model of gpu_time_model.h, term by term on levels made by hand: memory at the
// efficient bandwidth and the SMs a level fills, a launch latency per kernel, the planning
// group's passes over the tasks, a host sync per level, a subtree per level with small tasks.

#include "renderer/bench/gpu_time_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/error_text.h"

namespace reel {
namespace {

GpuSpec simple_gpu() {
    GpuSpec g;
    g.name = "test";
    g.bandwidth_gb_s = 1000;  // 1e9 bytes a ms at efficiency 1
    g.bandwidth_efficiency = 1.0;
    g.sms = 100;
    g.launch_us = 4;
    g.sync_us = 10;
    g.memory_latency_us = 0.5;
    g.subtree_op_ns = 20;
    return g;
}

BuildTraffic traffic(std::vector<double> level_bytes) {
    BuildTraffic t;
    t.level_bytes = std::move(level_bytes);
    return t;
}

// One large task of 1M triangles: 1954 groups of 512 fill every SM.
LevelWork one_large_level() {
    LevelWork l;
    l.triangles = 1000000;
    l.tasks = l.large_tasks = 1;
    return l;
}

TEST(GpuTimeModel, AFullLevelMovesItsBytesAtTheBandwidth) {
    const std::vector<LevelWork> levels = {one_large_level()};
    const GpuBuildPrediction p =
        predict_gpu_build(simple_gpu(), levels, traffic({2e9}), BuildSettings{});
    EXPECT_DOUBLE_EQ(p.memory_ms, 2.0);
    EXPECT_EQ(p.launches, 5 + 4 + 1);  // fixed, large stage, emission
    EXPECT_DOUBLE_EQ(p.launch_ms, 10 * 4e-3);
    EXPECT_DOUBLE_EQ(p.planning_ms, 4 * 1 * 0.5e-3);
    EXPECT_DOUBLE_EQ(p.sync_ms, 10e-3);
    EXPECT_DOUBLE_EQ(p.subtree_ms, 0);
    EXPECT_DOUBLE_EQ(p.total_ms(), 2.0 + 0.04 + 0.002 + 0.01);
    EXPECT_EQ(p.levels, 1);
}

TEST(GpuTimeModel, AFewGroupsDrawOnlyTheirShareOfTheBandwidth) {
    LevelWork l;
    l.triangles = 5 * 512;  // 5 medium groups of 100 SMs: a twentieth of the bandwidth
    l.tasks = l.medium_tasks = 5;
    const std::vector<LevelWork> levels = {l};
    const GpuBuildPrediction p =
        predict_gpu_build(simple_gpu(), levels, traffic({1e9}), BuildSettings{});
    EXPECT_DOUBLE_EQ(p.memory_ms, 20.0);
    EXPECT_EQ(p.launches, 5 + 3 + 1);
}

TEST(GpuTimeModel, PlanningGrowsWithTheLevelsTasks) {
    LevelWork l;
    l.triangles = 25600 * 100;
    l.tasks = l.medium_tasks = 25600;  // 100 per planning work-item (wg_plan 256)
    const std::vector<LevelWork> levels = {l};
    const GpuBuildPrediction p =
        predict_gpu_build(simple_gpu(), levels, traffic({0}), BuildSettings{});
    EXPECT_DOUBLE_EQ(p.planning_ms, 4 * 100 * 0.5e-3);
}

TEST(GpuTimeModel, ASubtreeLevelWaitsForTheLargestSubtree) {
    LevelWork l;
    l.triangles = l.small_triangles = 1000;
    l.tasks = l.small_tasks = 10;
    const std::vector<LevelWork> levels = {one_large_level(), l};
    BuildSettings settings;
    settings.small_threshold = 257;  // the largest small task: 256 triangles, log2(64) = 6
    const GpuBuildPrediction p = predict_gpu_build(simple_gpu(), levels, traffic({0, 0}), settings);
    EXPECT_DOUBLE_EQ(p.subtree_ms, 256 * 6 * 20e-6);
    EXPECT_EQ(p.launches, 5 + 5 + 3);  // the subtree level: build, place, emit
    EXPECT_DOUBLE_EQ(p.sync_ms, 2 * 10e-3);
}

TEST(GpuTimeModel, GpusAreKnownByName) {
    EXPECT_EQ(gpu_spec("h100-sxm").bandwidth_gb_s, 3350);
    EXPECT_EQ(gpu_spec("h100-sxm").sms, 132);
    EXPECT_EQ(test::error_text([] { gpu_spec("rtx"); }),
              "--gpu-model: unknown GPU 'rtx' (known: h100-sxm, h100-pcie, h200, a100-sxm)");
}

}  // namespace
}  // namespace reel
