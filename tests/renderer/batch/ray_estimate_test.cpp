// The ray-count model of bvh.builder: auto: the most rays whitted.cl can spawn for a frame,
// by kind, and predictions scaled by what earlier frames used of it.

#include "renderer/batch/ray_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace reel {
namespace {

// A scene of `materials` and `lights` point lights; the model reads no triangles.
FrameScene scene_of(std::vector<Material> materials, int lights) {
    FrameScene s;
    s.materials = std::move(materials);
    s.lights.resize(static_cast<std::size_t>(lights));
    return s;
}

RenderSettings settings_of(int width, int height, int spp, int max_depth) {
    RenderSettings r;
    r.width = width;
    r.height = height;
    r.spp = spp;
    r.max_depth = max_depth;
    return r;
}

Material mirror() {
    Material m;
    m.mirror = 1.0f;
    return m;
}

Material glass() {
    Material m;
    m.transmission = 1.0f;
    return m;
}

TEST(RayBound, PrimaryRaysArePixelsTimesTheSampleGrid) {
    const FrameScene s = scene_of({Material{}}, 0);
    EXPECT_EQ(ray_bound(s, settings_of(64, 36, 1, 6)).primary, 64.0 * 36);
    EXPECT_EQ(ray_bound(s, settings_of(64, 36, 6, 6)).primary, 64.0 * 36 * 6);  // 3 x 2
    EXPECT_EQ(ray_bound(s, settings_of(10, 10, 7, 6)).primary, 700.0);          // 7 x 1
}

TEST(RayBound, WithoutMirrorsOrGlassThereAreNoSecondaryRaysWhateverMaxDepth) {
    Material shiny;  // a highlight and emission reflect no rays
    shiny.specular = 1.0f;
    shiny.emission = glm::vec3(2.0f);
    for (const int depth : {0, 6, 64}) {
        const RayCounts r =
            ray_bound(scene_of({Material{}, shiny}, 2), settings_of(8, 8, 4, depth));
        EXPECT_EQ(r.secondary, 0.0) << depth;
        EXPECT_EQ(r.shadow, 2 * r.primary) << depth;  // one shadow ray per light per hit
        EXPECT_EQ(r.total(), 3 * r.primary) << depth;
    }
}

TEST(RayBound, MirrorsBranchOncePerHitAndGlassTwice) {
    const RenderSettings three = settings_of(8, 8, 1, 3);
    // 1 + 1 + 1 + 1 traced rays per sample down to depth 3, one light.
    const RayCounts m = ray_bound(scene_of({Material{}, mirror()}, 1), three);
    EXPECT_EQ(m.secondary, 3 * m.primary);
    EXPECT_EQ(m.shadow, 4 * m.primary);
    // 1 + 2 + 4 + 8 with glass, which also reflects.
    const RayCounts g = ray_bound(scene_of({mirror(), glass()}, 1), three);
    EXPECT_EQ(g.secondary, 14 * g.primary);
    EXPECT_EQ(g.shadow, 15 * g.primary);
    // max_depth 0 traces the camera rays only.
    EXPECT_EQ(ray_bound(scene_of({glass()}, 1), settings_of(8, 8, 1, 0)).secondary, 0.0);
}

TEST(RayBound, NoLightsNoShadowRaysAndADeepGlassTreeDoesNotOverflow) {
    const RayCounts r = ray_bound(scene_of({glass()}, 0), settings_of(1920, 1080, 16, 64));
    EXPECT_EQ(r.shadow, 0.0);
    EXPECT_GT(r.secondary, 1e20);  // 2^65 per sample
    EXPECT_TRUE(std::isfinite(r.total()));
}

TEST(RayPrediction, ScalesEachKindByTheFractionEarlierFramesUsed) {
    const RayCounts bound{1000, 4000, 3000};
    const RayCounts used = bound_fractions({1000, 1000, 300}, bound);
    EXPECT_EQ(used.primary, 1.0);
    EXPECT_EQ(used.shadow, 0.25);
    EXPECT_EQ(used.secondary, 0.1);
    const RayCounts next = predicted_rays({2000, 8000, 3000}, used);
    EXPECT_EQ(next.primary, 2000.0);
    EXPECT_EQ(next.shadow, 2000.0);
    EXPECT_EQ(next.secondary, 300.0);
    // A kind with no bound keeps a fraction of 1, so a later frame that allows it (a mirror
    // appears) is predicted at its bound, not at 0.
    EXPECT_EQ(bound_fractions({10, 0, 0}, {10, 0, 0}).secondary, 1.0);
    EXPECT_EQ(predicted_rays(bound, {1, 1, 1}).total(), bound.total());
}

}  // namespace
}  // namespace reel
