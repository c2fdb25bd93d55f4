#include "bvh/embree_builder.h"

#include <gtest/gtest.h>

#include <limits>

#include "bvh/sweep_builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "bvh_fixtures.h"
#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

using test::hard_case;
using test::random_soup;
using Quality = EmbreeBuilder::Quality;

Bvh build_valid(const std::vector<Triangle>& tris, const BuildSettings& s, Quality q) {
    EmbreeBuilder builder(s, q);
    Bvh bvh = builder.build(tris);
    const auto r = validate(bvh, tris, s);
    EXPECT_TRUE(r.ok) << builder.name() << ": " << to_string(r);
    return bvh;
}

TEST(EmbreeBuilder, Names) {
    EXPECT_STREQ(EmbreeBuilder(BuildSettings{}, Quality::high).name(), "embree");
    EXPECT_STREQ(EmbreeBuilder(BuildSettings{}, Quality::medium).name(), "embree-medium");
    EXPECT_STREQ(EmbreeBuilder(BuildSettings{}, Quality::low).name(), "embree-low");
}

TEST(EmbreeBuilder, ZeroTrianglesGiveNoNodes) {
    const Bvh bvh = build_valid({}, BuildSettings{}, Quality::high);
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_TRUE(bvh.tri_indices.empty());
}

TEST(EmbreeBuilder, OneTriangleIsOneLeaf) {
    const Bvh bvh = build_valid(random_soup(1, 3), BuildSettings{}, Quality::high);
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count, 1);
}

class EmbreeHardCase : public testing::TestWithParam<std::string> {};

TEST_P(EmbreeHardCase, BuildsValidTree) {
    const auto tris = hard_case(GetParam());
    ASSERT_FALSE(tris.empty());
    BuildSettings fine;
    fine.leaf_size = 1;
    fine.max_leaf_size = 2;
    for (Quality q : {Quality::high, Quality::medium, Quality::low}) {
        build_valid(tris, BuildSettings{}, q);
        build_valid(tris, fine, q);
    }
}

INSTANTIATE_TEST_SUITE_P(HardCases, EmbreeHardCase, testing::ValuesIn(test::hard_case_names()),
                         [](const auto& info) { return test::hard_case_test_name(info.param); });

TEST(EmbreeBuilder, RespectsLeafSizes) {
    BuildSettings s;
    s.leaf_size = 2;
    s.max_leaf_size = 8;
    const auto tris = random_soup(5000, 12);
    const Bvh bvh = build_valid(tris, s, Quality::high);
    EXPECT_LE(tree_stats(bvh, s).max_leaf_tris, 8);
}

TEST(EmbreeBuilder, LeavesAboveEmbreesLimitStayValid) {
    BuildSettings s;
    s.leaf_size = 40;  // above RTC_BUILD_MAX_PRIMITIVES_PER_LEAF (32): clamped
    s.max_leaf_size = 64;
    s.small_threshold = 256;
    build_valid(random_soup(2000, 13), s, Quality::high);
}

TEST(EmbreeBuilder, DepthCapMatchesOurs) {
    // 2000 triangles in leaves of <= 16 need exactly 7 levels below the root (Embree splits by
    // object median near the cap): depth 7 is the deepest that max_depth 8 allows.
    BuildSettings s;
    s.max_depth = 8;
    s.leaf_size = 1;
    s.max_leaf_size = 16;
    const Bvh bvh = build_valid(random_soup(2000, 14), s, Quality::high);
    EXPECT_EQ(tree_stats(bvh, s).max_depth, 7);
    // 2100 do not fit 8 levels of leaves <= 16, and Embree has no oversized-leaf fallback at
    // the cap: an Error.
    EmbreeBuilder builder(s, Quality::high);
    const std::string e = test::error_text([&] { builder.build(random_soup(2100, 15)); });
    EXPECT_NE(e.find("depth limit reached"), std::string::npos) << e;
}

TEST(EmbreeBuilder, RejectsNonFiniteTriangles) {
    auto tris = random_soup(10, 9);
    tris[3].v0.x = std::numeric_limits<float>::infinity();
    EmbreeBuilder builder(BuildSettings{}, Quality::high);
    EXPECT_EQ(test::error_text([&] { builder.build(tris); }),
              "triangle 3 has a non-finite vertex (nan or inf)");
}

TEST(EmbreeBuilder, RecordsBuildTime) {
    EmbreeBuilder builder(BuildSettings{}, Quality::high);
    builder.build(random_soup(10000, 16));
    EXPECT_GT(builder.last_timings().total_ms, 0.0);
}

// The sweep builder is the quality oracle: Embree's binned SAH must not beat it by more than
// noise on the same cost model.
TEST(EmbreeBuilder, SweepSahIsNoWorseThanEmbreeHigh) {
    for (const auto& [k_t, k_i] : {std::pair{1.0f, 1.0f}, std::pair{2.0f, 1.0f}}) {
        BuildSettings s;
        s.k_traversal = k_t;
        s.k_intersect = k_i;
        const auto tris = random_soup(20000, 17, 1.0f, 0.02f);
        const double sweep = sah_cost(SweepBuilder(s).build(tris), s);
        const double embree = sah_cost(build_valid(tris, s, Quality::high), s);
        EXPECT_LE(sweep, embree * 1.02)
            << "K_T " << k_t << ": sweep " << sweep << ", embree " << embree;
    }
}

}  // namespace
}  // namespace reel
