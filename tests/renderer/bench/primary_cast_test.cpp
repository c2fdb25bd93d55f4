// PrimaryCaster (renderer/bench/primary_cast.h): closest hits of the primary rays without shading.
// Each ray's hit is checked against a brute-force double-precision search over every
// triangle, against the Whitted kernel's coverage of the same rays, and across the trees of
// every builder.

#include "renderer/bench/primary_cast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "bvh/builder.h"
#include "renderer/trace/scene_upload.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

glm::dvec3 vertex(const f32x4& v) { return {v.x, v.y, v.z}; }

// Möller-Trumbore in double: the distance to the nearest triangle, its index in *prim (-1 if
// none) and the second-nearest distance in *runner_up (a tie when they nearly coincide).
double brute_force(const std::vector<Triangle>& tris, glm::dvec3 org, glm::dvec3 dir, int* prim,
                   double* runner_up) {
    const double inf = std::numeric_limits<double>::infinity();
    double best = inf, second = inf;
    *prim = -1;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const glm::dvec3 a = vertex(tris[i].v0), e1 = vertex(tris[i].v1) - a,
                         e2 = vertex(tris[i].v2) - a;
        const glm::dvec3 p = glm::cross(dir, e2);
        const double det = glm::dot(e1, p);
        if (det == 0) continue;
        const glm::dvec3 s = org - a;
        const double u = glm::dot(s, p) / det;
        const glm::dvec3 q = glm::cross(s, e1);
        const double v = glm::dot(dir, q) / det;
        const double t = glm::dot(e2, q) / det;
        if (u < 0 || v < 0 || u + v > 1 || !(t > 0)) continue;
        if (t < best) {
            second = best;
            best = t;
            *prim = static_cast<int>(i);
        } else if (t < second) {
            second = t;
        }
    }
    *runner_up = second;
    return best;
}

// The rays of kernels/trace/camera_ray.h in double, in PrimaryHits order.
std::vector<glm::dvec3> directions(const TraceParams& p) {
    std::vector<glm::dvec3> out;
    const glm::dvec3 f(p.forward_x, p.forward_y, p.forward_z), r(p.right_x, p.right_y, p.right_z),
        u(p.up_x, p.up_y, p.up_z);
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x)
            for (int j = 0; j < p.samples_y; ++j)
                for (int i = 0; i < p.samples_x; ++i) {
                    const double px = x + (i + 0.5) / p.samples_x, py = y + (j + 0.5) / p.samples_y;
                    out.push_back(glm::normalize(f + (2 * px / p.width - 1) * r +
                                                 (1 - 2 * py / p.height) * u));
                }
    return out;
}

TEST(PrimaryCast, EveryRayFindsTheClosestTriangle) {
    test::TestScene t = test::shadows_scene();
    t.settings.width = 37;  // partial tiles on the right and at the bottom
    t.settings.height = 21;
    t.settings.spp = 4;
    const test::DeviceScene d = test::build_on_device(t.scene.triangles);
    PrimaryCaster caster(test::shared_context());
    const PrimaryHits hits = caster.cast(d.triangles, d.bvh, t.camera, t.settings);
    const TraceParams p =
        to_trace_params(t.camera, t.settings, 0, static_cast<int>(t.scene.triangles.size()));
    const std::vector<glm::dvec3> dirs = directions(p);
    ASSERT_EQ(hits.prims.size(), dirs.size());
    ASSERT_EQ(hits.t.size(), dirs.size());
    EXPECT_GT(hits.cast_ms, 0.0);
    EXPECT_GT(hits.layout_ms, 0.0);
    const glm::dvec3 eye(p.eye_x, p.eye_y, p.eye_z);
    int hit_rays = 0, missed_edges = 0, other_triangle = 0;
    for (std::size_t r = 0; r < dirs.size(); ++r) {
        int prim = -1;
        double runner_up = 0;
        const double t_ref = brute_force(t.scene.triangles, eye, dirs[r], &prim, &runner_up);
        hit_rays += prim >= 0;
        if ((prim >= 0) != (hits.prims[r] >= 0)) {
            ++missed_edges;  // float and double disagree on a silhouette edge
            continue;
        }
        if (prim < 0) {
            EXPECT_TRUE(std::isinf(hits.t[r]));
            continue;
        }
        EXPECT_NEAR(hits.t[r], t_ref, 1e-4 * t_ref) << "ray " << r;
        // Another triangle only where two are hit at (nearly) the same distance: shared edges.
        if (hits.prims[r] != prim) {
            ++other_triangle;
            EXPECT_LT(runner_up - t_ref, 1e-4 * t_ref) << "ray " << r;
        }
    }
    EXPECT_GT(hit_rays, static_cast<int>(dirs.size()) / 2);
    EXPECT_LE(missed_edges, static_cast<int>(dirs.size()) / 500) << missed_edges;
    EXPECT_LE(other_triangle, static_cast<int>(dirs.size()) / 100) << other_triangle;
}

// The Whitted kernel traces the same rays through the same traversal: a pixel is covered
// (alpha 1 at spp 1) exactly when its ray hits.
TEST(PrimaryCast, HitsExactlyWhereTheWhittedKernelCovers) {
    for (const test::TestScene& t : {test::shadows_scene(), test::mirror_scene()}) {
        RenderSettings settings = t.settings;
        settings.spp = 1;
        const test::DeviceScene d = test::build_on_device(t.scene.triangles);
        PrimaryCaster caster(test::shared_context());
        const PrimaryHits hits = caster.cast(d.triangles, d.bvh, t.camera, settings);
        Tracer tracer(test::shared_context());
        const Image image = tracer.render(t.scene, d.triangles, d.bvh, t.camera, settings, nullptr);
        ASSERT_EQ(hits.prims.size() * 4, image.rgba.size());
        int differ = 0, covered = 0;
        for (std::size_t r = 0; r < hits.prims.size(); ++r) {
            const bool hit = image.rgba[4 * r + 3] > 0.5f;
            covered += hit;
            differ += hit != (hits.prims[r] >= 0);
        }
        EXPECT_EQ(differ, 0);
        EXPECT_GT(covered, 0);
    }
}

// The same rays through every builder's tree, and through one whose leaves hold more than
// REEL_WIDE_INLINE_COUNT triangles: the same slab and triangle tests over other boxes, so the
// same closest distance for every ray, and the same triangle but where two are hit at
// exactly that distance.
TEST(PrimaryCast, ClosestHitsDoNotDependOnTheTree) {
    test::TestScene t = test::mirror_scene();
    t.settings.spp = 1;
    PrimaryCaster caster(test::shared_context());
    const test::DeviceScene g = test::build_on_device(t.scene.triangles);
    const PrimaryHits reference = caster.cast(g.triangles, g.bvh, t.camera, t.settings);
    std::vector<std::pair<std::string, BuildSettings>> trees;
    for (const std::string& builder : builder_names())
        if (builder != kDeviceBuilder) trees.push_back({builder, {}});
    BuildSettings big;
    big.leaf_size = 24;
    big.max_leaf_size = 64;
    trees.push_back({kDeviceBuilder, big});
    for (const auto& [builder, settings] : trees) {
        SCOPED_TRACE(builder + " leaf " + std::to_string(settings.leaf_size));
        const test::DeviceScene d = test::build_on_device(t.scene.triangles, builder, settings);
        const PrimaryHits h = caster.cast(d.triangles, d.bvh, t.camera, t.settings);
        ASSERT_EQ(h.prims.size(), reference.prims.size());
        int other_triangle = 0;
        for (std::size_t r = 0; r < h.prims.size(); ++r) {
            EXPECT_EQ(h.t[r], reference.t[r]) << "ray " << r;
            other_triangle += h.prims[r] != reference.prims[r];
        }
        EXPECT_LE(other_triangle, 2);
    }
}

TEST(PrimaryCast, TilesAndSpansCastTheSameHits) {
    const test::TestScene t = test::mirror_scene();
    const test::DeviceScene d = test::build_on_device(t.scene.triangles);
    RenderSettings settings;
    settings.width = 45;
    settings.height = 19;
    settings.spp = 4;
    PrimaryCaster tiles(test::shared_context()), spans(test::shared_context());
    tiles.set_pixel_mapping(PixelMapping::tiles);
    spans.set_pixel_mapping(PixelMapping::spans);
    const PrimaryHits a = tiles.cast(d.triangles, d.bvh, t.camera, settings);
    const PrimaryHits b = spans.cast(d.triangles, d.bvh, t.camera, settings);
    ASSERT_EQ(a.prims.size(), 45u * 19u * 4u);
    EXPECT_EQ(a.prims, b.prims);
    ASSERT_EQ(a.t.size(), b.t.size());
    EXPECT_EQ(std::memcmp(a.t.data(), b.t.data(), a.t.size() * sizeof(float)), 0);
}

TEST(PrimaryCast, EmptySceneMissesEverywhere) {
    const test::TestScene t = test::shadows_scene();
    FrameScene empty;
    const test::DeviceScene d = test::build_on_device(empty.triangles);
    PrimaryCaster caster(test::shared_context());
    RenderSettings settings = t.settings;
    settings.width = 9;
    settings.height = 7;
    const PrimaryHits hits = caster.cast(d.triangles, d.bvh, t.camera, settings);
    ASSERT_EQ(hits.prims.size(), 63u * static_cast<unsigned>(settings.spp));
    for (std::size_t r = 0; r < hits.prims.size(); ++r) {
        EXPECT_EQ(hits.prims[r], -1);
        EXPECT_TRUE(std::isinf(hits.t[r]));
    }
}

TEST(PrimaryCast, InvalidSettingsAreErrors) {
    const test::TestScene t = test::shadows_scene();
    const test::DeviceScene d = test::build_on_device(t.scene.triangles);
    PrimaryCaster caster(test::shared_context());
    RenderSettings settings = t.settings;
    settings.width = 0;
    EXPECT_THROW(caster.cast(d.triangles, d.bvh, t.camera, settings), Error);
}

}  // namespace
}  // namespace reel
