#include "bvh/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bvh/sweep_builder.h"
#include "bvh_fixtures.h"

namespace reel {
namespace {

using test::hand_tree;
using test::random_soup;

bool has_error(const ValidationReport& r, const std::string& needle) {
    for (const auto& e : r.errors)
        if (e.find(needle) != std::string::npos) return true;
    return false;
}

// A valid tree with inner nodes at several depths and leaves of several triangles.
struct SweepTree {
    std::vector<Triangle> triangles = random_soup(200, 42);
    BuildSettings settings;
    Bvh bvh;
    SweepTree() {
        settings.leaf_size = 2;
        bvh = SweepBuilder(settings).build(triangles);
    }
    std::size_t first_leaf() const {
        for (std::size_t i = 0; i < bvh.nodes.size(); ++i)
            if (bvh.nodes[i].count > 1) return i;
        return 0;
    }
    std::size_t deep_inner() const {  // an inner node that is not the root
        for (std::size_t i = 1; i < bvh.nodes.size(); ++i)
            if (bvh.nodes[i].count == 0) return i;
        return 0;
    }
};

TEST(Validate, AcceptsHandBuiltTree) {
    const auto h = hand_tree();
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_EQ(r.error_count, 0);
    EXPECT_EQ(r.reachable_nodes, 3);
    EXPECT_EQ(r.leaves, 2);
    EXPECT_EQ(r.max_depth, 1);
    EXPECT_EQ(r.max_leaf_tris, 2);
}

TEST(Validate, AcceptsSweepTree) {
    const SweepTree t;
    const auto r = validate(t.bvh, t.triangles, t.settings);
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_GT(r.max_depth, 3);
    ASSERT_NE(t.first_leaf(), 0u);
    ASSERT_NE(t.deep_inner(), 0u);
}

TEST(Validate, EmptyBvhForZeroTrianglesIsValid) {
    const auto r = validate(Bvh{}, {}, BuildSettings{});
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_EQ(r.reachable_nodes, 0);
}

TEST(Validate, RejectsAnyNodeForZeroTriangles) {
    Bvh bvh;
    bvh.nodes.push_back(BvhNode{});  // what an "empty leaf" would look like: count 0
    const auto r = validate(bvh, {}, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "0 triangles but 1 nodes")) << to_string(r);
}

TEST(Validate, RejectsMissingRoot) {
    auto h = hand_tree();
    h.bvh.nodes.clear();
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "no root node")) << to_string(r);
}

TEST(Validate, RejectsDuplicatedTriangleIndex) {
    auto h = hand_tree();
    h.bvh.tri_indices[1] = 0;  // boxes still match: triangles 0 and 1 have the same box
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "triangle 0 is referenced 2 times")) << to_string(r);
    EXPECT_TRUE(has_error(r, "triangle 1 is in no reachable leaf")) << to_string(r);

    SweepTree t;
    t.bvh.tri_indices[1] = t.bvh.tri_indices[0];
    EXPECT_FALSE(validate(t.bvh, t.triangles, t.settings).ok);
}

TEST(Validate, RejectsDroppedTriangle) {
    auto h = hand_tree();
    h.bvh.nodes[1].count = 1;  // triangle 1 falls out; the leaf's box is unchanged
    auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "triangle 1 is in no reachable leaf")) << to_string(r);
    EXPECT_EQ(r.error_count, 1) << to_string(r);

    h = hand_tree();
    h.bvh.tri_indices.pop_back();
    r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "tri_indices has 2 entries for 3 triangles")) << to_string(r);
}

void expect_each_component_checked(const SweepTree& tree, std::size_t node) {
    for (int c = 0; c < 6; ++c) {
        for (int outward = 0; outward < 2; ++outward) {
            SweepTree t = tree;
            BvhNode& n = t.bvh.nodes[node];
            float* fields[6] = {&n.min_x, &n.min_y, &n.min_z, &n.max_x, &n.max_y, &n.max_z};
            const float inf = std::numeric_limits<float>::infinity();
            const bool down = (c < 3) == (outward == 1);  // enlarge or shrink by 1 ulp
            *fields[c] = std::nextafter(*fields[c], down ? -inf : inf);
            const auto r = validate(t.bvh, t.triangles, t.settings);
            EXPECT_FALSE(r.ok) << "node " << node << " component " << c;
            EXPECT_TRUE(has_error(r, "box is not the union")) << to_string(r);
        }
    }
}

TEST(Validate, RejectsBoxChangedByOneUlp) {
    const SweepTree t;
    expect_each_component_checked(t, 0);
    expect_each_component_checked(t, t.deep_inner());
    expect_each_component_checked(t, t.first_leaf());
}

TEST(Validate, ComparesBoxesBitwise) {
    auto h = hand_tree();
    h.bvh.nodes[0].min_x = -0.0f;  // == 0.0f, but not the bits triangle_bounds() gives
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "node 0's box")) << to_string(r);
}

TEST(Validate, RejectsCycle) {
    SweepTree t;
    t.bvh.nodes[t.deep_inner()].left_or_first = t.bvh.nodes[0].left_or_first;
    auto r = validate(t.bvh, t.triangles, t.settings);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "reached more than once")) << to_string(r);

    auto h = hand_tree();
    h.bvh.nodes[0].left_or_first = 0;  // the root is its own left child
    r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "node 0 is reached more than once")) << to_string(r);
}

TEST(Validate, RejectsEmptyLeaf) {
    // count 0 turns the leaf into an inner node whose "children" are wherever its first
    // index points.
    auto h = hand_tree();
    h.bvh.nodes[2].count = 0;
    auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "outside")) << to_string(r);

    SweepTree t;
    t.bvh.nodes[t.first_leaf()].count = 0;
    EXPECT_FALSE(validate(t.bvh, t.triangles, t.settings).ok);

    h = hand_tree();
    h.bvh.nodes[2].count = -1;
    r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "negative count")) << to_string(r);
}

TEST(Validate, RejectsEmptyBox) {
    auto h = hand_tree();
    std::swap(h.bvh.nodes[2].min_y, h.bvh.nodes[2].max_y);
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "node 2 has an empty box")) << to_string(r);
}

TEST(Validate, RejectsTooDeepTree) {
    BuildSettings deep;
    deep.leaf_size = 1;
    deep.max_leaf_size = 1;
    const auto tris = random_soup(1000, 7);
    const Bvh bvh = SweepBuilder(deep).build(tris);
    ASSERT_TRUE(validate(bvh, tris, deep).ok);

    BuildSettings shallow = deep;
    shallow.max_depth = 8;
    const auto r = validate(bvh, tris, shallow);
    EXPECT_FALSE(r.ok);
    EXPECT_GT(r.max_depth, 7);
    EXPECT_TRUE(has_error(r, "deeper than bvh.max_depth 8 allows (7)")) << to_string(r);
}

TEST(Validate, RejectsOversizedLeafAboveDepthCap) {
    const auto h = hand_tree();
    BuildSettings s;
    s.leaf_size = 1;
    s.max_leaf_size = 1;
    const auto r = validate(h.bvh, h.triangles, s);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "leaf 1 at depth 1 holds 2 triangles")) << to_string(r);
}

TEST(Validate, AcceptsOversizedLeafOnlyAtDepthCap) {
    BuildSettings s;
    s.leaf_size = 1;
    s.max_leaf_size = 1;
    s.max_depth = 8;
    const auto tris = random_soup(1000, 8);
    const Bvh bvh = SweepBuilder(s).build(tris);
    auto r = validate(bvh, tris, s);
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_EQ(r.max_depth, 7);
    EXPECT_GT(r.max_leaf_tris, 1);

    // One level more allowed: depth 7 is no longer the cap, so those leaves are too big.
    s.max_depth = 9;
    r = validate(bvh, tris, s);
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "more than bvh.max_leaf_size 1")) << to_string(r);
}

TEST(Validate, RejectsChildIndexOutOfRange) {
    auto h = hand_tree();
    h.bvh.nodes[0].left_or_first = 2;  // right child would be node 3
    auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "inner node 0 has children 2 and 3, outside 0..2")) << to_string(r);

    h.bvh.nodes[0].left_or_first = -1;
    r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
}

TEST(Validate, RejectsLeafRangeOutOfRange) {
    auto h = hand_tree();
    h.bvh.nodes[2].count = 2;  // [2, 4) of 3 indices
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "leaf 2 references tri_indices [2, 4)")) << to_string(r);
}

TEST(Validate, RejectsTriangleIndexOutOfRange) {
    auto h = hand_tree();
    h.bvh.tri_indices[2] = 3;
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_FALSE(r.ok);
    EXPECT_TRUE(has_error(r, "tri_indices[2] = 3")) << to_string(r);
}

TEST(Validate, ReportsOnlyTheFirstErrors) {
    SweepTree t;
    for (auto& i : t.bvh.tri_indices) i = 0;
    const auto r = validate(t.bvh, t.triangles, t.settings);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(static_cast<int>(r.errors.size()), kMaxReportedErrors);
    EXPECT_GT(r.error_count, 199);  // 199 triangles are in no leaf
    EXPECT_NE(to_string(r).find("more"), std::string::npos);
}

TEST(Validate, IgnoresUnreachableNodes) {
    auto h = hand_tree();
    h.bvh.nodes.push_back(BvhNode{5, 5, 5, 0, -5, -5, -5, 7});  // garbage, never reached
    const auto r = validate(h.bvh, h.triangles, BuildSettings{});
    EXPECT_TRUE(r.ok) << to_string(r);
    EXPECT_EQ(r.reachable_nodes, 3);
}

}  // namespace
}  // namespace reel
