#include "bvh/tree_stats.h"

#include <gtest/gtest.h>

#include "bvh/sweep_builder.h"
#include "bvh/validate.h"
#include "bvh_fixtures.h"

namespace reel {
namespace {

BuildSettings costs(float k_traversal, float k_intersect) {
    BuildSettings s;
    s.k_traversal = k_traversal;
    s.k_intersect = k_intersect;
    return s;
}

TEST(SahCost, HandBuiltTreeMatchesHandComputedValue) {
    // Areas 10 (root), 6 and 6 (leaves of 2 and 1 triangles):
    // K_T * 10/10 + K_I * 2 * 6/10 + K_I * 1 * 6/10 = 1.5 + 2.4 + 1.2.
    const auto h = test::hand_tree();
    EXPECT_DOUBLE_EQ(sah_cost(h.bvh, costs(1.5f, 2.0f)), 5.1);
    EXPECT_DOUBLE_EQ(sah_cost(h.bvh, costs(1.0f, 1.0f)), 1.0 + 1.2 + 0.6);
}

TEST(SahCost, SingleLeafCostsIntersectionsOnly) {
    Bvh bvh;
    bvh.nodes = {BvhNode{0, 0, 0, 0, 1, 2, 3, 7}};
    bvh.tri_indices.resize(7);
    EXPECT_DOUBLE_EQ(sah_cost(bvh, costs(3.0f, 0.5f)), 3.5);
}

TEST(SahCost, ZeroAreaRootTakesEveryRatioAsOne) {
    auto h = test::hand_tree();
    for (auto& n : h.bvh.nodes) {
        n.min_x = n.max_x = 4;
        n.min_y = n.max_y = 5;
        n.min_z = n.max_z = 6;
    }
    // K_T * 1 + K_I * 2 * 1 + K_I * 1 * 1
    EXPECT_DOUBLE_EQ(sah_cost(h.bvh, costs(1.5f, 2.0f)), 7.5);
}

TEST(SahCost, ZeroForEmptyBvh) { EXPECT_EQ(sah_cost(Bvh{}, BuildSettings{}), 0.0); }

TEST(SahCost, HugeBoxesDoNotOverflow) {
    // Root 2e30 x 1e30 x 1e30: float areas would be inf.
    Bvh bvh;
    bvh.nodes = {BvhNode{-1e30f, 0, 0, 1, 1e30f, 1e30f, 1e30f, 0},
                 BvhNode{-1e30f, 0, 0, 0, 0, 1e30f, 1e30f, 1},
                 BvhNode{0, 0, 0, 1, 1e30f, 1e30f, 1e30f, 1}};
    bvh.tri_indices = {0, 1};
    EXPECT_NEAR(sah_cost(bvh, BuildSettings{}), 1.0 + 0.6 + 0.6, 1e-12);
}

TEST(TreeStats, HandBuiltTree) {
    auto h = test::hand_tree();
    h.bvh.nodes.push_back(BvhNode{0, 0, 0, 0, 9, 9, 9, 99});  // unreachable: not counted
    const TreeStats s = tree_stats(h.bvh, costs(1.5f, 2.0f));
    EXPECT_EQ(s.triangles, 3);
    EXPECT_EQ(s.nodes, 3);
    EXPECT_EQ(s.leaves, 2);
    EXPECT_EQ(s.max_depth, 1);
    EXPECT_EQ(s.max_leaf_tris, 2);
    EXPECT_DOUBLE_EQ(s.avg_leaf_tris, 1.5);
    EXPECT_DOUBLE_EQ(s.sah_cost, 5.1);
}

TEST(TreeStats, EmptyBvhIsAllZero) {
    const TreeStats s = tree_stats(Bvh{}, BuildSettings{});
    EXPECT_EQ(s.triangles, 0);
    EXPECT_EQ(s.nodes, 0);
    EXPECT_EQ(s.leaves, 0);
    EXPECT_EQ(s.max_depth, 0);
    EXPECT_EQ(s.avg_leaf_tris, 0.0);
    EXPECT_EQ(s.sah_cost, 0.0);
}

TEST(TreeStats, AgreesWithValidateOnABuiltTree) {
    const auto tris = test::random_soup(3000, 11);
    const BuildSettings settings;
    const Bvh bvh = SweepBuilder(settings).build(tris);
    const auto r = validate(bvh, tris, settings);
    ASSERT_TRUE(r.ok) << to_string(r);
    const TreeStats s = tree_stats(bvh, settings);
    EXPECT_EQ(s.triangles, 3000);
    EXPECT_EQ(s.nodes, r.reachable_nodes);
    EXPECT_EQ(s.nodes, 2 * s.leaves - 1);
    EXPECT_EQ(s.leaves, r.leaves);
    EXPECT_EQ(s.max_depth, r.max_depth);
    EXPECT_EQ(s.max_leaf_tris, r.max_leaf_tris);
    // The root alone costs K_T; every triangle costs at least K_I * A(leaf) / A(root) > 0.
    EXPECT_GT(s.sah_cost, 1.0);
    EXPECT_LT(s.sah_cost, 3000.0);  // the single-leaf tree's cost
}

}  // namespace
}  // namespace reel
