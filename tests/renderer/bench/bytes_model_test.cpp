#include "renderer/bench/bytes_model.h"

#include <gtest/gtest.h>

namespace reel {
namespace {

// 1000 triangles: the root as one medium task of one group (which splits it from its local
// bins: no partials), then two small tasks, each finished as a subtree; 7 nodes. Worked by
// hand from the model in bytes_model.h.
TEST(BytesModel, HandComputedTinyBuild) {
    const std::vector<LevelWork> levels = {{1000, 0, 1, 0, 1, 0, 0, 1},
                                           {1000, 1000, 2, 0, 0, 0, 0, 0, 2}};
    const BuildTraffic t = estimate_build_traffic(1000, 7, levels, BuildSettings{});
    EXPECT_DOUBLE_EQ(t.bounds_bytes, 84000);    // 1000 x (48 + 32 + 4)
    EXPECT_DOUBLE_EQ(t.finalize_bytes, 40252);  // 7 x 36 + 1000 x 40
    ASSERT_EQ(t.level_bytes.size(), 2u);
    // 116 x 1000 + 1 group map record x 48 + 1 task x 424
    EXPECT_DOUBLE_EQ(t.level_bytes[0], 116000 + 48 + 424);
    // 40 x 1000 + 96 x (7 nodes / 1000 triangles) x 1000 + 2 tasks x 424
    EXPECT_DOUBLE_EQ(t.level_bytes[1], 40000 + 672 + 2 * 424);
    EXPECT_DOUBLE_EQ(t.total_bytes, 84000 + 40252 + 116472 + 41520);
}

// A large node (40000 > 32768 triangles) bins with top_bins (64) in its 3 groups and 1
// reduction group.
TEST(BytesModel, LargeNodesUseTopBins) {
    const std::vector<LevelWork> levels = {{40000, 0, 1, 3, 0, 1}};
    const BuildTraffic t = estimate_build_traffic(40000, 1, levels, BuildSettings{});
    const double partial64 = 3 * 64 * 48 + 16;
    EXPECT_DOUBLE_EQ(partial_bins_bytes(64), partial64);
    EXPECT_DOUBLE_EQ(t.level_bytes[0],
                     116.0 * 40000 + 3 * (2 * partial64 + 48) + 2 * partial64 + 424);
}

// The GPU shape's groups share one bin row, so its partition reads the bins once more to
// count the sides: 4 B more per binned triangle, nothing more per subtree triangle.
TEST(BytesModel, RecountedSidesAddTheBinsOnceMore) {
    const std::vector<LevelWork> levels = {{1000, 0, 1, 0, 1, 0, 0, 1},
                                           {1000, 1000, 2, 0, 0, 0, 0, 0, 2}};
    const BuildTraffic shared = estimate_build_traffic(1000, 7, levels, BuildSettings{}, true);
    const BuildTraffic own = estimate_build_traffic(1000, 7, levels, BuildSettings{});
    EXPECT_DOUBLE_EQ(shared.level_bytes[0] - own.level_bytes[0], 4 * 1000);
    EXPECT_DOUBLE_EQ(shared.level_bytes[1], own.level_bytes[1]);
}

// Medium tasks of one group each are split by that group from its local bins: their level
// moves no partial bins, only the group-map records.
TEST(BytesModel, SoleGroupMediumTasksMoveNoPartials) {
    LevelWork several{1000, 0, 1, 0, 2, 0};
    several.medium_tasks = 1;
    LevelWork sole = several;
    sole.medium_groups = 1;
    const std::vector<LevelWork> a = {several}, b = {sole};
    const double partial16 = 3 * 16 * 48 + 16;
    EXPECT_DOUBLE_EQ(estimate_build_traffic(1000, 1, a, {}).level_bytes[0],
                     116000 + 2 * (2 * partial16 + 48) + 424);
    EXPECT_DOUBLE_EQ(estimate_build_traffic(1000, 1, b, {}).level_bytes[0], 116000 + 48 + 424);
}

TEST(BytesModel, LevelWorkTakesTheCounters) {
    LevelCounters c{};
    c.tasks = 3;
    c.triangles = 900;
    c.small_triangles = 300;
    c.large_groups = 1;
    c.medium_groups = 2;
    c.reduce_groups = 1;
    const std::vector<LevelWork> w = level_work(std::vector<LevelCounters>{c});
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].triangles, 900);
    EXPECT_EQ(w[0].small_triangles, 300);
    EXPECT_EQ(w[0].tasks, 3);
    EXPECT_EQ(w[0].large_groups, 1);
    EXPECT_EQ(w[0].medium_groups, 2);
    EXPECT_EQ(w[0].reduce_groups, 1);
}

TEST(BytesModel, EmptyBuildMovesNothing) {
    const BuildTraffic t = estimate_build_traffic(0, 0, {}, BuildSettings{});
    EXPECT_DOUBLE_EQ(t.total_bytes, 0);
}

}  // namespace
}  // namespace reel
