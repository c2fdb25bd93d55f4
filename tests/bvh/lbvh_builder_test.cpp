// The Morton-order builder (bvh/lbvh_builder.h): valid trees on the inputs that break Morton
// builders (codes that collide, centroids that coincide, no extent along an axis, 0-2
// triangles), the same bytes build after build, the depth cap, the non-finite error, and SAH
// within a measured bound of the sweep oracle.

#include "bvh/lbvh_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bvh/builder_adapters.h"
#include "bvh/lbvh_launch_plan.h"
#include "bvh/sweep_builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "kernels/host/growing_buffer.h"
#include "tests/bvh/device_builder_fixtures.h"
#include "tests/support/error_text.h"
#include "tests/support/random_triangles.h"

namespace reel {
namespace {

using test::random_triangles;
using test::same_bytes;
using test::shared_context;

DownloadingBuilder lbvh(const BuildSettings& settings = {}) {
    return DownloadingBuilder(shared_context(),
                              std::make_unique<LbvhBuilder>(shared_context(), settings));
}

// Builds, validates and returns the tree.
Bvh expect_valid(const std::vector<Triangle>& tris, const BuildSettings& settings = {}) {
    DownloadingBuilder builder = lbvh(settings);
    Bvh bvh = builder.build(tris);
    const ValidationReport r = validate(bvh, tris, settings);
    EXPECT_TRUE(r.ok) << to_string(r);
    return bvh;
}

Triangle tri_at(float x, float y, float z, float s) {
    return Triangle{{x, y, z, 0}, {x + s, y, z, 0}, {x, y + s, z, 0}};
}

TEST(LbvhBuilder, EmptyInputGivesEmptyBvh) {
    const Bvh b = lbvh().build({});
    EXPECT_TRUE(b.nodes.empty());
    EXPECT_TRUE(b.tri_indices.empty());
}

TEST(LbvhBuilder, TinyInputs) {
    for (int n : {1, 2, 3, 4, 5, 6, 17}) {
        SCOPED_TRACE(n);
        const Bvh b = expect_valid(random_triangles(n, 10 + n));
        if (n <= BuildSettings{}.leaf_size) {
            EXPECT_EQ(b.nodes.size(), 1u) << "a leaf root";
        }
    }
}

// Nodes are numbered depth-first with the left child first and a node's children side by side.
TEST(LbvhBuilder, NodesAreNumberedDepthFirst) {
    EXPECT_GT(test::expect_numbered_depth_first(expect_valid(random_triangles(5000, 31))), 100);
}

TEST(LbvhBuilder, SameInputGivesByteIdenticalBvh) {
    const std::vector<Triangle> tris = random_triangles(30000, 4);
    DownloadingBuilder builder = lbvh();
    const Bvh a = builder.build(tris);
    EXPECT_TRUE(same_bytes(a, builder.build(tris)));
    EXPECT_TRUE(same_bytes(a, lbvh().build(tris))) << "a second builder, fresh buffers";
}

TEST(LbvhBuilder, BuffersAreReusedAcrossSizes) {
    DownloadingBuilder builder = lbvh();
    const std::vector<Triangle> big = random_triangles(8000, 13), small = random_triangles(700, 14);
    const Bvh first = builder.build(big);
    const Bvh small_tree = builder.build(small);
    EXPECT_TRUE(validate(small_tree, small, BuildSettings{}).ok);
    EXPECT_TRUE(same_bytes(small_tree, lbvh().build(small)));
    EXPECT_TRUE(same_bytes(first, builder.build(big)));
}

// Equal codes split in the middle: a balanced tree of leaves of leaf_size or fewer.
TEST(LbvhBuilder, AllTrianglesIdentical) {
    const std::vector<Triangle> tris(3000, tri_at(1, 2, 3, 0.5f));
    const BuildSettings settings;
    const Bvh b = expect_valid(tris, settings);
    const ValidationReport r = validate(b, tris, settings);
    EXPECT_LE(r.max_leaf_tris, settings.max_leaf_size);
    EXPECT_LE(r.max_depth, static_cast<int>(std::ceil(std::log2(3000.0))));
}

TEST(LbvhBuilder, EveryTriangleOnOnePoint) {
    expect_valid(std::vector<Triangle>(1000, Triangle{{5, 5, 5, 0}, {5, 5, 5, 0}, {5, 5, 5, 0}}));
}

TEST(LbvhBuilder, AllCentroidsEqualButBoxesDiffer) {
    std::vector<Triangle> tris;
    for (int i = 1; i <= 500; ++i) {
        const float s = 0.01f * i;
        tris.push_back(Triangle{{-s, -s, 0, 0}, {s, s, 0, 0}, {s, -s, 0, 0}});
    }
    expect_valid(tris);
}

// 2000 triangles in one Morton cell beside one far away: every code but one collides.
TEST(LbvhBuilder, CollidingMortonCodes) {
    std::vector<Triangle> tris = random_triangles(2000, 15, 1e-4f, 1e-5f);
    tris.push_back(tri_at(100, 100, 100, 1));
    const Bvh b = expect_valid(tris);
    EXPECT_LE(validate(b, tris, BuildSettings{}).max_depth, 2 + 11) << "one split, then halving";
}

TEST(LbvhBuilder, FlatAxisDegenerateTrianglesAndExtremeScales) {
    std::vector<Triangle> flat = random_triangles(3000, 5);
    for (auto& t : flat) t.v0.z = t.v1.z = t.v2.z = 0.0f;
    expect_valid(flat);
    std::vector<Triangle> slivers = random_triangles(3000, 16);
    for (auto& t : slivers) t.v2 = t.v1;  // zero area
    expect_valid(slivers);
    expect_valid(random_triangles(3000, 6, 1e7f, 1e3f));
    expect_valid(random_triangles(3000, 7, 1e-7f, 1e-9f));
    std::vector<Triangle> mixed = random_triangles(1500, 8, 1e7f, 1e5f);
    const std::vector<Triangle> small = random_triangles(1500, 9, 1e-7f, 1e-8f);
    mixed.insert(mixed.end(), small.begin(), small.end());
    expect_valid(mixed);
}

// At the depth cap (max_depth - 1, as validate() counts) a node stays a leaf of all its
// triangles, however many.
TEST(LbvhBuilder, DepthCapMakesLeaves) {
    BuildSettings capped;
    capped.max_depth = 8;
    const std::vector<Triangle> tris = random_triangles(5000, 17);
    const Bvh b = expect_valid(tris, capped);
    const ValidationReport r = validate(b, tris, capped);
    EXPECT_EQ(r.max_depth, capped.max_depth - 1);
    EXPECT_GT(r.max_leaf_tris, capped.max_leaf_size);
}

TEST(LbvhBuilder, RejectsNonFiniteVertices) {
    std::vector<Triangle> tris = random_triangles(1000, 11);
    tris[613].v2.x = std::numeric_limits<float>::quiet_NaN();
    DownloadingBuilder builder = lbvh();
    const std::string e = test::error_text([&] { builder.build(tris); });
    EXPECT_NE(e.find("triangle 613"), std::string::npos) << e;
    tris[613].v2.x = std::numeric_limits<float>::infinity();
    EXPECT_NE(test::error_text([&] { builder.build(tris); }).find("triangle 613"),
              std::string::npos);
    tris[613].v2.x = 0.0f;
    EXPECT_TRUE(validate(builder.build(tris), tris, BuildSettings{}).ok) << "and recovers";
}

// Morton splits ignore the SAH; only the leaves are its choice. Measured on random soups of
// these sizes: 1.08-1.20 of sweep; the meshes of ../shared/data are in builders_test.
TEST(LbvhBuilder, SahWithinBoundOfSweep) {
    const BuildSettings settings;
    for (int n : {500, 5000, 40000}) {
        SCOPED_TRACE(n);
        const std::vector<Triangle> tris = random_triangles(n, 50 + n);
        const double sweep = sah_cost(SweepBuilder(settings).build(tris), settings);
        const double cost = sah_cost(expect_valid(tris, settings), settings);
        EXPECT_LE(cost, 1.5 * sweep);
        EXPECT_GE(cost, sweep * 0.98) << "sweep is the better tree";
    }
}

// The statistics reduced on the device, with the root's height as the depth.
TEST(LbvhBuilder, TreeStatisticsOnTheDeviceMatchTheHost) {
    for (const auto& tris : {random_triangles(20000, 41), random_triangles(3, 42),
                             std::vector<Triangle>(3000, tri_at(1, 2, 3, 0))}) {
        LbvhBuilder builder(shared_context(), BuildSettings{});
        test::expect_device_stats_match(builder, tris, BuildSettings{});
    }
}

TEST(LbvhBuilder, ReportsDeviceTimingsAndLaunches) {
    DownloadingBuilder builder = lbvh();
    builder.build(random_triangles(20000, 12));
    const BuildTimings& t = builder.last_timings();
    EXPECT_TRUE(t.on_device);
    EXPECT_GT(t.device_ms, 0.0);
    EXPECT_GT(t.levels, 5);
    EXPECT_GT(t.launches, 3 * t.levels);
}

// The launch plan (bvh/lbvh_launch_plan.h) is what the builder queues: 30 code bits plus
// bit_width(n - 1) levels, or max_depth, and at 1M triangles 269 launches.
TEST(LbvhBuilder, LaunchPlanCountsLevelsAndLaunches) {
    EXPECT_EQ(lbvh_level_limit(1, 64), 31);
    EXPECT_EQ(lbvh_level_limit(1 << 20, 64), 51);
    EXPECT_EQ(lbvh_level_limit((1 << 20) + 1, 64), 52);
    EXPECT_EQ(lbvh_level_limit(1000000, 16), 16);
    const LbvhLaunches l = lbvh_launches(51);
    EXPECT_EQ(l.sort, 12);
    EXPECT_EQ(l.hierarchy, 1 + 3 * 50);
    EXPECT_EQ(l.summarize, 51);
    EXPECT_EQ(l.place, 51);
    EXPECT_EQ(l.total(), 269);
    for (const int max_depth : {64, 9}) {
        SCOPED_TRACE(max_depth);
        BuildSettings settings;
        settings.max_depth = max_depth;
        DownloadingBuilder builder = lbvh(settings);
        builder.build(random_triangles(3000, 9));
        const int levels = lbvh_level_limit(3000, max_depth);
        EXPECT_EQ(builder.last_timings().launches, lbvh_launches(levels).total());
        EXPECT_EQ(builder.last_level_nodes().size(), static_cast<std::size_t>(levels));
    }
}

// The level records a build leaves are its hierarchy: one root, two children per split of
// the level above, leaves (at most leaf_size triangles) for the rest, 2n - 1 nodes at most,
// and none past the tree's depth.
TEST(LbvhBuilder, LevelNodesAreTheHierarchysLevels) {
    DownloadingBuilder builder = lbvh();
    EXPECT_TRUE(builder.last_level_nodes().empty()) << "no build yet";
    const int n = 5000;
    const Bvh bvh = builder.build(random_triangles(n, 21));
    const std::vector<int> nodes = builder.last_level_nodes();
    ASSERT_GT(nodes.size(), 2u);
    EXPECT_EQ(nodes[0], 1);
    EXPECT_EQ(nodes[1], 2);
    long long total = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        EXPECT_EQ(nodes[k] % (k == 0 ? 1 : 2), 0) << "level " << k;
        total += nodes[k];
    }
    EXPECT_LE(total, 2LL * n - 1);
    EXPECT_GE(total, static_cast<long long>(bvh.nodes.size())) << "leaves swallow subtrees";
    EXPECT_GE(total, 2LL * n / BuildSettings{}.leaf_size - 1) << "leaves of <= leaf_size";
    EXPECT_EQ(nodes.back(), 0) << "levels are queued for deeper trees than this one";
    builder.build({});
    EXPECT_TRUE(builder.last_level_nodes().empty());
}

}  // namespace
}  // namespace reel
