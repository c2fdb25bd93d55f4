// The lbvh GPU time model of lbvh_time_model.h, term by term on counts made by hand: the bytes
// of each stage (counted here from the record sizes, not from the model's constants), memory
// at the efficient bandwidth and the share of the SMs a launch's groups fill, a launch latency
// per kernel of the launch plan (levels from lbvh_level_limit), the split search's probes, one
// host sync; how it grows with n; its gpu_model.csv row.

#include "renderer/bench/lbvh_time_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bvh/lbvh_launch_plan.h"
#include "tests/renderer/bench/simple_gpu.h"

namespace reel {
namespace {

using test::simple_gpu;

constexpr long long kMillion = 1000000;
// The modelled grid: 1024 groups of 256 work-items; a radix histogram per group.
constexpr double kGroups = 1024;
constexpr double kHistograms = kGroups * 256 * 4;

// A root that splits, one child of it that splits, then nothing: 4 levels queued.
const std::vector<int> kFewLevels = {1, 2, 2, 0};

const LbvhStagePrediction& stage(const LbvhBuildPrediction& p, const std::string& name) {
    for (const LbvhStagePrediction& s : p.stages)
        if (s.name == name) return s;
    ADD_FAILURE() << "no stage " << name;
    return p.stages.front();
}

// Every level but the root of a tree of equal halves down to leaves of 4 triangles, then the
// empty levels the builder queues below it.
std::vector<int> balanced_levels(long long n) {
    std::vector<int> levels(static_cast<std::size_t>(lbvh_level_limit(static_cast<int>(n), 64)));
    long long nodes = 1, size = n;
    for (int& l : levels) {
        l = static_cast<int>(nodes);
        if (size <= 4) nodes = 0;
        nodes *= 2, size = (size + 1) / 2;
    }
    return levels;
}

TEST(LbvhTimeModel, BoundsAndSortMoveTheirBytesAtTheBandwidth) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), kFewLevels, kMillion, 5);
    const double n = kMillion;
    // prim_bounds 48 + 32 + 4, reduce_bounds 1024 Bounds6 of 48 and two boxes, morton 32 + 8.
    const LbvhStagePrediction& bounds = stage(p, "bounds");
    EXPECT_DOUBLE_EQ(bounds.bytes, 84 * n + kGroups * 48 + 64 + 40 * n);
    // The reduction is one group's: 1/100 of the bandwidth.
    EXPECT_NEAR(bounds.memory_ms, (124 * n + 100 * (kGroups * 48 + 64)) / 1e9, 1e-12);
    EXPECT_EQ(bounds.launches, 3);
    // Four passes: pairs read twice and written once, the histograms written, read and
    // written by the scan, read by the scatter; the last pass writes the ids.
    const LbvhStagePrediction& sort = stage(p, "sort");
    EXPECT_DOUBLE_EQ(sort.bytes, 4 * (24 * n + 4 * kHistograms) + 4 * n);
    EXPECT_NEAR(sort.memory_ms, sort.bytes / 1e9, 1e-12);  // every launch fills the SMs
    EXPECT_EQ(sort.launches, 12);
    EXPECT_DOUBLE_EQ(sort.planning_ms, 0);
}

TEST(LbvhTimeModel, HierarchyLevelsSearchTheirSplits) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), kFewLevels, kMillion, 5);
    const LbvhStagePrediction& h = stage(p, "hierarchy");
    // lbvh_root 16 + 8; per level count (16 a node, 4 a group), offsets (8 a group, the level
    // record), write (16 a node; per split the two ends 16, two children and an index 36, the
    // probes 8 each): the root searches 1M (20 probes), level 1 500K (19), level 2 splits none.
    const double partials = kGroups * 4, offsets = 2 * partials + 8;
    const double level0 = (16 + partials) + offsets + (16 + 52 + 20 * 8);
    const double level1 = (32 + partials) + offsets + (32 + 52 + 19 * 8);
    const double level2 = (32 + partials) + offsets + 32;
    EXPECT_DOUBLE_EQ(h.bytes, 24 + level0 + level1 + level2);
    EXPECT_DOUBLE_EQ(h.planning_ms, (20 + 19) * 0.5e-3);
    // Levels of one group draw 1/100 of the bandwidth; the offsets' 1024 counts take 4 groups.
    const double one_group = 24 + level0 + level1 + level2 - 3 * offsets;
    EXPECT_NEAR(h.memory_ms, (one_group * 100 + 3 * offsets * 25) / 1e9, 1e-12);
    EXPECT_EQ(h.launches, 1 + 3 * 3);
    EXPECT_EQ(p.empty_levels, 1);
}

TEST(LbvhTimeModel, SummarizeAndPlaceCountNodesAndTriangles) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), kFewLevels, kMillion, 5);
    // Per node 16 + 36, per split node 72 more; every triangle's id and box once (36).
    EXPECT_DOUBLE_EQ(stage(p, "summarize").bytes, (52 + 72) + (104 + 72) + 104 + 36.0 * kMillion);
    EXPECT_EQ(stage(p, "summarize").launches, 4);
    // place_level 84 a node; emit_nodes 8 a hierarchy node, 80 a BVH node.
    EXPECT_DOUBLE_EQ(stage(p, "place").bytes, 84 * 5 + 8 * 5 + 80 * 5);
    EXPECT_EQ(stage(p, "place").launches, 4 + 1);
}

TEST(LbvhTimeModel, TotalsAddTheStagesAndOneHostSync) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), kFewLevels, kMillion, 5);
    const GpuBuildPrediction& t = p.total;
    EXPECT_EQ(t.builder, "lbvh");
    double memory = 0, planning = 0, bytes = 0;
    for (const LbvhStagePrediction& s : p.stages)
        memory += s.memory_ms, planning += s.planning_ms, bytes += s.bytes;
    EXPECT_DOUBLE_EQ(t.memory_ms, memory);
    EXPECT_DOUBLE_EQ(t.planning_ms, planning);
    EXPECT_DOUBLE_EQ(t.bytes, bytes);
    EXPECT_EQ(t.launches, 3 + 12 + 10 + 4 + 5);
    EXPECT_DOUBLE_EQ(t.launch_ms, t.launches * 4e-3);
    EXPECT_DOUBLE_EQ(t.sync_ms, 10e-3);
    EXPECT_DOUBLE_EQ(t.subtree_ms, 0);
    EXPECT_EQ(t.levels, 4);
    EXPECT_DOUBLE_EQ(t.total_ms(), memory + planning + t.launch_ms + 10e-3);
}

// The launches are the plan's for the levels the build queued: 269 at 1M (51 levels), ten
// more at 4M (two more code bits' worth of levels), fewer under a depth cap.
TEST(LbvhTimeModel, LaunchesFollowTheLevelLimit) {
    const GpuSpec g = simple_gpu();
    const GpuBuildPrediction m =
        predict_lbvh_build(g, balanced_levels(kMillion), kMillion, 1).total;
    EXPECT_EQ(m.levels, 51);
    EXPECT_EQ(m.launches, 269);
    EXPECT_DOUBLE_EQ(m.launch_ms, 269 * 4e-3);
    const GpuBuildPrediction four =
        predict_lbvh_build(g, balanced_levels(4 * kMillion), 4 * kMillion, 1).total;
    EXPECT_EQ(four.launches, 269 + 2 * 5);
    const std::vector<int> capped(lbvh_level_limit(kMillion, 16), 1);
    EXPECT_EQ(predict_lbvh_build(g, capped, kMillion, 1).total.launches, lbvh_launches(16).total());
}

// The bytes grow with n but for the per-group histograms and counts, which are fixed by the
// grid; the memory time grows slower still, as a level of fewer groups than SMs takes as long
// whatever its size; the launches grow with log n. At 1M on an H100 the launches are the
// larger term, and memory's share grows with n.
TEST(LbvhTimeModel, MemoryScalesWithTrianglesLaunchesWithLevels) {
    const GpuSpec& h100 = gpu_spec("h100-sxm");
    const LbvhBuildPrediction m = predict_lbvh_build(h100, balanced_levels(kMillion), kMillion, 1);
    const LbvhBuildPrediction f =
        predict_lbvh_build(h100, balanced_levels(4 * kMillion), 4 * kMillion, 1);
    const double reduce = kGroups * 48 + 64;  // reduce_bounds' fixed bytes
    EXPECT_DOUBLE_EQ(stage(f, "bounds").bytes - reduce, 4 * (stage(m, "bounds").bytes - reduce));
    EXPECT_DOUBLE_EQ(stage(f, "sort").bytes - 16 * kHistograms,
                     4 * (stage(m, "sort").bytes - 16 * kHistograms));
    EXPECT_GT(f.total.bytes / m.total.bytes, 3.8);
    EXPECT_LT(f.total.bytes / m.total.bytes, 4.0);
    EXPECT_GT(f.total.memory_ms / m.total.memory_ms, 3.0);
    EXPECT_LT(f.total.memory_ms / m.total.memory_ms, 4.0);
    EXPECT_EQ(f.total.launches - m.total.launches, 2 * 5);  // two levels more
    EXPECT_GT(m.total.launch_ms, 2 * m.total.memory_ms);
    EXPECT_GT(f.total.memory_ms / f.total.total_ms(), m.total.memory_ms / m.total.total_ms());
    EXPECT_GT(f.total.planning_ms, m.total.planning_ms) << "deeper searches";
    EXPECT_EQ(m.empty_levels, 51 - 19) << "balanced: 19 levels deep, 51 queued";
}

TEST(LbvhTimeModel, NothingIsLaunchedForNoTriangles) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), {}, 0, 0);
    EXPECT_EQ(p.total.launches, 0);
    EXPECT_DOUBLE_EQ(p.total.total_ms(), 0);
    EXPECT_EQ(p.total.builder, "lbvh");
}

TEST(LbvhTimeModel, CsvRowNamesTheBuilder) {
    const std::vector<std::string>& columns = gpu_model_csv_columns();
    ASSERT_EQ(columns.back(), "builder");
    const GpuSpec& h100 = gpu_spec("h100-sxm");
    const LbvhBuildPrediction p = predict_lbvh_build(h100, kFewLevels, kMillion, 5);
    const std::vector<std::string> row =
        gpu_model_csv_row("s", 0, kMillion, h100, p.total, 30, "cpu");
    ASSERT_EQ(row.size(), columns.size());
    EXPECT_EQ(row.back(), "lbvh");
    EXPECT_EQ(row[3], "h100-sxm");
    EXPECT_EQ(row[9], "34");  // launches
    EXPECT_EQ(gpu_model_csv_row("s", 0, 1, h100, GpuBuildPrediction{}, 1, "cpu").back(), "gpu");
}

TEST(LbvhTimeModel, StagesTextAndAssumptionsCarryTheFigures) {
    const LbvhBuildPrediction p = predict_lbvh_build(simple_gpu(), kFewLevels, kMillion, 5);
    const std::string text = lbvh_stages_text(p);
    EXPECT_EQ(text.find("4 levels queued, 1 past the tree's depth: bounds "), 0u) << text;
    EXPECT_NE(text.find("; sort "), std::string::npos) << text;
    EXPECT_NE(text.find("(12 launches 0.048,"), std::string::npos) << text;
    const std::string a = lbvh_model_assumptions(gpu_spec("h100-sxm"));
    EXPECT_NE(a.find("1024 groups of 256 work-items"), std::string::npos) << a;
    EXPECT_NE(a.find("not implemented"), std::string::npos) << a;
    EXPECT_NE(a.find("4.0 us per kernel"), std::string::npos) << a;
}

}  // namespace
}  // namespace reel
