#include "bvh/sweep_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>

#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "bvh_fixtures.h"
#include "kernels/host/error.h"
#include "kernels/shared/aabb.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

using test::hard_case;
using test::random_soup;

Bvh build_valid(const std::vector<Triangle>& tris, const BuildSettings& s) {
    Bvh bvh = SweepBuilder(s).build(tris);
    const auto r = validate(bvh, tris, s);
    EXPECT_TRUE(r.ok) << to_string(r);
    return bvh;
}

double half_area(float lx, float ly, float lz, float hx, float hy, float hz) {
    const double dx = double(hx) - lx, dy = double(hy) - ly, dz = double(hz) - lz;
    return dx * dy + dy * dz + dz * dx;
}

double half_area(const BvhNode& n) {
    return half_area(n.min_x, n.min_y, n.min_z, n.max_x, n.max_y, n.max_z);
}

TEST(SweepBuilder, IsNamedSweep) { EXPECT_STREQ(SweepBuilder(BuildSettings{}).name(), "sweep"); }

TEST(SweepBuilder, ZeroTrianglesGiveNoNodes) {
    const Bvh bvh = build_valid({}, BuildSettings{});
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_TRUE(bvh.tri_indices.empty());
}

TEST(SweepBuilder, OneTriangleIsOneLeaf) {
    const auto tris = random_soup(1, 3);
    const Bvh bvh = build_valid(tris, BuildSettings{});
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count, 1);
    EXPECT_EQ(bvh.nodes[0].left_or_first, 0);
    EXPECT_EQ(bvh.tri_indices, std::vector<std::uint32_t>{0});
}

TEST(SweepBuilder, LeafSizeTrianglesAreOneLeaf) {
    const auto tris = random_soup(4, 4);
    const Bvh bvh = build_valid(tris, BuildSettings{});  // leaf_size 4
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count, 4);
}

TEST(SweepBuilder, LeafSizeOneSplitsDownToSingleTriangles) {
    BuildSettings s;
    s.leaf_size = 1;
    s.max_leaf_size = 1;
    for (int n : {2, 3, 17}) {
        const auto tris = random_soup(n, 5);
        const Bvh bvh = build_valid(tris, s);
        EXPECT_EQ(bvh.nodes.size(), 2u * n - 1);
        for (const auto& node : bvh.nodes) EXPECT_LE(node.count, 1);
    }
}

class SweepHardCase : public testing::TestWithParam<std::string> {};

TEST_P(SweepHardCase, BuildsValidTree) {
    const auto tris = hard_case(GetParam());
    ASSERT_FALSE(tris.empty());
    BuildSettings defaults;
    build_valid(tris, defaults);
    BuildSettings fine;  // the deepest trees, to stress degenerate splits
    fine.leaf_size = 1;
    fine.max_leaf_size = 2;
    build_valid(tris, fine);
}

INSTANTIATE_TEST_SUITE_P(HardCases, SweepHardCase, testing::ValuesIn(test::hard_case_names()),
                         [](const auto& info) { return test::hard_case_test_name(info.param); });

TEST(SweepBuilder, IdenticalTrianglesSplitByIndexMedian) {
    const auto tris = hard_case("identical");  // 100 copies: SAH never gains
    const Bvh bvh = build_valid(tris, BuildSettings{});
    std::vector<std::uint32_t> identity(100);
    std::iota(identity.begin(), identity.end(), 0u);
    EXPECT_EQ(bvh.tri_indices, identity);
    // 100 -> 50 -> 25 -> 12 | 13, all at most max_leaf_size 16.
    const TreeStats st = tree_stats(bvh, BuildSettings{});
    EXPECT_EQ(st.leaves, 8);
    EXPECT_EQ(st.max_depth, 3);
    EXPECT_EQ(st.max_leaf_tris, 13);
}

TEST(SweepBuilder, MedianSplitAlongLargestCentroidExtentWhenSahDeclines) {
    // Spread along y; K_T so large that no split beats a leaf.
    auto tris = random_soup(100, 6, 0.1f, 0.01f);
    for (auto& t : tris) {
        t.v0.y *= 100;
        t.v1.y *= 100;
        t.v2.y *= 100;
    }
    BuildSettings s;
    s.k_traversal = 1000;
    const Bvh bvh = build_valid(tris, s);
    const TreeStats st = tree_stats(bvh, s);
    EXPECT_EQ(st.leaves, 8);  // 100 -> 50 -> 25 -> 12 | 13
    EXPECT_EQ(st.max_leaf_tris, 13);

    // Every left-subtree centroid is at or below every right-subtree centroid in y.
    const auto centroid_y = [&](std::uint32_t id) {
        return aabb_centroid(triangle_bounds(tris[id])).y;
    };
    const BvhNode& root = bvh.nodes[0];
    ASSERT_EQ(root.count, 0);
    float left_max = -std::numeric_limits<float>::infinity();
    float right_min = std::numeric_limits<float>::infinity();
    for (int k = 0; k < 50; ++k) left_max = std::max(left_max, centroid_y(bvh.tri_indices[k]));
    for (int k = 50; k < 100; ++k) right_min = std::min(right_min, centroid_y(bvh.tri_indices[k]));
    EXPECT_LE(left_max, right_min);
}

TEST(SweepBuilder, RootSplitIsTheBestOverEveryPositionOfEveryAxis) {
    const auto tris = random_soup(64, 7, 1.0f, 0.3f);
    const std::uint32_t n = 64;
    // Brute force, independent of the builder: sort by centroid per axis, try every prefix.
    double best = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::uint32_t> ids(n);
        std::iota(ids.begin(), ids.end(), 0u);
        const auto key = [&](std::uint32_t i) {
            const f32x4 c = aabb_centroid(triangle_bounds(tris[i]));
            return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
        };
        std::stable_sort(ids.begin(), ids.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
        for (std::uint32_t k = 1; k < n; ++k) {
            double sum = 0;
            for (int side = 0; side < 2; ++side) {
                const std::uint32_t lo = side == 0 ? 0 : k, hi = side == 0 ? k : n;
                Aabb b = triangle_bounds(tris[ids[lo]]);
                for (std::uint32_t j = lo + 1; j < hi; ++j) {
                    const Aabb t = triangle_bounds(tris[ids[j]]);
                    b.lo.x = std::min(b.lo.x, t.lo.x), b.lo.y = std::min(b.lo.y, t.lo.y);
                    b.lo.z = std::min(b.lo.z, t.lo.z), b.hi.x = std::max(b.hi.x, t.hi.x);
                    b.hi.y = std::max(b.hi.y, t.hi.y), b.hi.z = std::max(b.hi.z, t.hi.z);
                }
                sum += half_area(b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z) * (hi - lo);
            }
            best = std::min(best, sum);
        }
    }
    const Bvh bvh = build_valid(tris, BuildSettings{});
    const BvhNode& root = bvh.nodes[0];
    ASSERT_EQ(root.count, 0);
    const auto subtree_tris = [&](std::size_t i) {
        std::vector<std::size_t> stack{i};
        int count = 0;
        while (!stack.empty()) {
            const BvhNode& node = bvh.nodes[stack.back()];
            stack.pop_back();
            if (node.count > 0) {
                count += node.count;
            } else {
                stack.push_back(node.left_or_first);
                stack.push_back(node.left_or_first + 1);
            }
        }
        return count;
    };
    const std::size_t l = root.left_or_first;
    const double got = half_area(bvh.nodes[l]) * subtree_tris(l) +
                       half_area(bvh.nodes[l + 1]) * subtree_tris(l + 1);
    EXPECT_NEAR(got, best, best * 1e-12);
}

TEST(SweepBuilder, DepthCapMakesLeavesOfWhatIsLeft) {
    BuildSettings s;
    s.max_depth = 8;
    s.leaf_size = 1;
    s.max_leaf_size = 4;
    const auto tris = random_soup(2000, 8);
    const Bvh bvh = build_valid(tris, s);
    const TreeStats st = tree_stats(bvh, s);
    EXPECT_EQ(st.max_depth, 7);
    EXPECT_GT(st.max_leaf_tris, 4);
}

TEST(SweepBuilder, IsDeterministic) {
    const auto tris = hard_case("soup_10000");
    SweepBuilder builder{BuildSettings{}};
    const Bvh a = builder.build(tris);
    const Bvh b = builder.build(tris);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(std::memcmp(a.nodes.data(), b.nodes.data(), a.nodes.size() * sizeof(BvhNode)), 0);
    EXPECT_EQ(a.tri_indices, b.tri_indices);
    EXPECT_GT(builder.last_timings().total_ms, 0.0);
}

TEST(SweepBuilder, RejectsNonFiniteTriangles) {
    auto tris = random_soup(10, 9);
    tris[5].v1.y = std::numeric_limits<float>::quiet_NaN();
    tris[7].v2.z = std::numeric_limits<float>::infinity();
    SweepBuilder builder{BuildSettings{}};
    EXPECT_EQ(test::error_text([&] { builder.build(tris); }),  // the NaN vertex
              "triangle 5 has a non-finite vertex (nan or inf)");
    tris[5] = tris[4];
    EXPECT_THROW(builder.build(tris), Error);  // the infinite vertex
}

TEST(SweepBuilder, RejectsInvalidSettings) {
    BuildSettings s;
    s.max_leaf_size = 2;  // below leaf_size 4
    EXPECT_THROW(SweepBuilder{s}, Error);
}

}  // namespace
}  // namespace reel
