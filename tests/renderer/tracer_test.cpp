// The OpenCL Whitted tracer against the independent double-precision reference tracer on
// feature scenes, plus ray counts, determinism and degenerate inputs.

#include "renderer/trace/tracer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/trace/reference_tracer.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

using test::TestScene;

// The bar: mean absolute error < 1e-3 and under 0.1% of pixels off by more than 0.02.
void expect_matches_reference(const TestScene& t, const char* name, ReferenceStats* ref_stats,
                              TraceStats* stats) {
    const Image device = test::render_device(t.scene, t.camera, t.settings, stats);
    const Image reference = render_reference(t.scene, t.camera, t.settings, ref_stats);
    ASSERT_TRUE(test::all_finite(device)) << name;
    ASSERT_TRUE(test::all_finite(reference)) << name;
    const test::ImageDiff d = test::compare_images(device, reference);
    test::dump_image(device, std::string(name) + "_device");
    test::dump_image(reference, std::string(name) + "_reference");
    std::printf("[ %s ] device vs reference: %s\n", name, test::describe(d).c_str());
    EXPECT_LT(d.mean_abs, 1e-3) << name << ": " << test::describe(d);
    EXPECT_LT(d.fraction_over, 1e-3) << name << ": " << test::describe(d);
    // Alpha (primary coverage) must agree as well.
    int alpha_off = 0;
    for (std::size_t p = 3; p < device.rgba.size(); p += 4)
        alpha_off += std::abs(device.rgba[p] - reference.rgba[p]) > 0.01f;
    EXPECT_LE(alpha_off, static_cast<int>(1e-3 * device.width * device.height)) << name;
}

// Counts are a property of the ray tree, so the two tracers agree up to the few rays whose
// branch decisions differ between float and double.
void expect_counts_close(const TraceStats& s, const ReferenceStats& r) {
    EXPECT_EQ(s.primary_rays, r.primary_rays);
    EXPECT_NEAR(double(s.shadow_rays), double(r.shadow_rays), 0.01 * r.shadow_rays + 8);
    EXPECT_NEAR(double(s.secondary_rays), double(r.secondary_rays), 0.01 * r.secondary_rays + 8);
}

TEST(Tracer, ShadowsMatchReference) {
    const TestScene t = test::shadows_scene();
    TraceStats stats;
    ReferenceStats ref;
    expect_matches_reference(t, "shadows", &ref, &stats);
    EXPECT_EQ(stats.primary_rays, 128LL * 80 * 4);
    EXPECT_GT(stats.shadow_rays, stats.primary_rays);  // three lights, most of them visible
    EXPECT_EQ(stats.secondary_rays, 0);                // no mirrors, no glass
    expect_counts_close(stats, ref);
    EXPECT_GT(stats.trace_ms, 0.0);
}

TEST(Tracer, MirrorMatchesReference) {
    const TestScene t = test::mirror_scene();
    TraceStats stats;
    ReferenceStats ref;
    expect_matches_reference(t, "mirror", &ref, &stats);
    EXPECT_GT(stats.secondary_rays, stats.primary_rays / 10);
    expect_counts_close(stats, ref);
}

TEST(Tracer, GlassWithTotalInternalReflectionMatchesReference) {
    const TestScene t = test::glass_scene();
    TraceStats stats;
    ReferenceStats ref;
    expect_matches_reference(t, "glass", &ref, &stats);
    // The scene must really exercise total internal reflection.
    std::printf("[ glass ] %lld total internal reflections, %lld secondary rays\n",
                ref.total_internal_reflections, ref.secondary_rays);
    EXPECT_GT(ref.total_internal_reflections, 1000);
    expect_counts_close(stats, ref);
}

// Every switch at once (textures, normals, mirror, refraction, specular, emission, all three
// light types): the switches must compose.
TEST(Tracer, AllFeaturesTogetherMatchReference) {
    TestScene t = test::mirror_scene();
    test::SceneBuilder b(t.scene);
    Material glass = test::diffuse({1.0f, 0.95f, 0.9f});
    glass.transmission = 0.9f;
    glass.mirror = 0.3f;
    glass.ior = 1.45f;
    b.sphere({-1.4, 0.61, 1.2}, 0.6, 24, 12, b.material(glass));
    Material lamp = test::diffuse({1.0f, 1.0f, 1.0f});
    lamp.emission = {3.0f, 2.0f, 1.0f};
    b.box({1.0, 0.16, 2.0}, {0.15, 0.15, 0.15}, 0.5, b.material(lamp));
    Light spot;
    spot.type = LightType::spot;
    spot.position = {-1.0f, 4.0f, 3.0f};
    spot.direction = glm::normalize(glm::vec3(-1.4f, 0.6f, 1.2f) - spot.position);
    spot.intensity = 20.0f;
    spot.inner_cone = 0.15f;
    spot.outer_cone = 0.3f;
    t.scene.lights.push_back(spot);
    t.settings.width = 96;
    t.settings.height = 60;
    t.settings.spp = 2;
    Tracer tracer(test::shared_context());
    test::render_device(t.scene, t.camera, t.settings, nullptr, &tracer);
    for (const char* name : {"REEL_HAS_NORMALS", "REEL_HAS_TEXTURES", "REEL_HAS_MIRROR",
                             "REEL_HAS_REFRACTION", "REEL_HAS_SPECULAR", "REEL_HAS_EMISSION",
                             "REEL_HAS_POINT", "REEL_HAS_SPOT", "REEL_HAS_DIRECTIONAL"})
        EXPECT_NE(tracer.last_defines().find(name), std::string::npos) << name;
    expect_matches_reference(t, "all_features", nullptr, nullptr);
}

TEST(Tracer, NonSquareSampleCountsMatchReference) {
    TestScene t = test::shadows_scene();
    t.settings.width = 72;
    t.settings.height = 40;
    for (int spp : {1, 2, 3, 6}) {
        t.settings.spp = spp;
        TraceStats stats;
        expect_matches_reference(t, ("shadows_spp" + std::to_string(spp)).c_str(), nullptr, &stats);
        EXPECT_EQ(stats.primary_rays, 72LL * 40 * spp);
    }
}

TEST(Tracer, RenderIsDeterministicAndReusesBuffers) {
    const TestScene t = test::mirror_scene();
    Tracer tracer(test::shared_context());
    const Image a = test::render_device(t.scene, t.camera, t.settings, nullptr, &tracer);
    const Image b = test::render_device(t.scene, t.camera, t.settings, nullptr, &tracer);
    EXPECT_EQ(a.rgba, b.rgba);
    // A smaller frame after a larger one reuses the grown buffers and still renders right.
    RenderSettings small = t.settings;
    small.width = 37;
    small.height = 21;
    const Image c = test::render_device(t.scene, t.camera, small, nullptr, &tracer);
    const Image r = render_reference(t.scene, t.camera, small);
    EXPECT_LT(test::compare_images(c, r).mean_abs, 1e-3);
}

// The counting variant renders the same image, bit for bit, and counts its work exactly: the
// same counts on a second render, at least one node per traced ray, nothing without it.
TEST(Tracer, WorkCountingKeepsTheImageAndCountsReproducibly) {
    const TestScene t = test::mirror_scene();
    Tracer tracer(test::shared_context());
    TraceStats plain, counted, again;
    const Image a = test::render_device(t.scene, t.camera, t.settings, &plain, &tracer);
    tracer.set_work_counting(true);
    const Image b = test::render_device(t.scene, t.camera, t.settings, &counted, &tracer);
    const Image c = test::render_device(t.scene, t.camera, t.settings, &again, &tracer);
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(b.rgba, c.rgba);
    EXPECT_EQ(plain.node_visits, 0);
    EXPECT_EQ(plain.triangle_tests, 0);
    EXPECT_EQ(counted.rays(), plain.rays());
    EXPECT_GE(counted.node_visits, counted.rays());  // every traced ray fetches the root
    EXPECT_GT(counted.triangle_tests, counted.primary_rays / 2);  // most primaries hit
    EXPECT_LE(counted.triangle_tests,
              counted.rays() * static_cast<long long>(t.scene.triangles.size()));
    EXPECT_EQ(again.node_visits, counted.node_visits);
    EXPECT_EQ(again.triangle_tests, counted.triangle_tests);
    tracer.set_work_counting(false);
    TraceStats off;
    test::render_device(t.scene, t.camera, t.settings, &off, &tracer);
    EXPECT_EQ(off.node_visits, 0);
}

TEST(Tracer, EmptySceneShowsBackground) {
    FrameScene scene;
    RenderSettings s;
    s.width = 20;
    s.height = 12;
    s.spp = 1;
    s.background = {0.25f, 0.5f, 0.75f};
    TraceStats stats;
    const Image img = test::render_device(scene, Camera{}, s, &stats);
    for (std::size_t p = 0; p < img.rgba.size(); p += 4) {
        ASSERT_EQ(img.rgba[p], 0.25f);
        ASSERT_EQ(img.rgba[p + 1], 0.5f);
        ASSERT_EQ(img.rgba[p + 2], 0.75f);
        ASSERT_EQ(img.rgba[p + 3], 0.0f);
    }
    EXPECT_EQ(stats.primary_rays, 20 * 12);
}

// Degenerate and extreme inputs: zero-area triangles, zero vertex normals, a light lying on
// a surface, coincident cone angles, ior 1, full mirror facing full glass, camera inside an
// object. None of it may produce NaN or Inf.
TEST(Tracer, DegenerateInputsGiveFiniteImages) {
    FrameScene scene;
    test::SceneBuilder b(scene);
    Material glass = test::diffuse({1, 1, 1});
    glass.transmission = 1.0f;
    glass.ior = 1.0f;
    Material mirror = test::diffuse({1, 1, 1});
    mirror.mirror = 1.0f;
    Material shiny = test::diffuse({0.5f, 0.5f, 0.5f});
    shiny.specular = 1.0f;
    shiny.shininess = 0.0f;
    const auto g = b.material(glass), m = b.material(mirror), s = b.material(shiny);
    b.quad({-3, 0, 3}, {3, 0, 3}, {3, 0, -3}, {-3, 0, -3}, s, 4);
    b.sphere({0, 1, 0}, 0.8, 12, 6, g);
    b.box({1.5, 0.5, 0}, {0.4, 0.4, 0.4}, 0.3, m);
    // Zero-area triangles: repeated vertex, collinear vertices, a single point.
    b.flat_triangle({0, 0.5, 1}, {0, 0.5, 1}, {1, 0.5, 1}, s);
    b.triangle({-1, 0.2, 1}, {0, 0.2, 1}, {1, 0.2, 1}, s, {0, 0, 0}, {0, 0, 0}, {0, 0, 0});
    b.triangle({2, 2, 2}, {2, 2, 2}, {2, 2, 2}, m, {0, 0, 0}, {0, 0, 0}, {0, 0, 0});
    // Zero vertex normals on a visible triangle: falls back to the geometric normal.
    b.triangle({-2.5, 0.01, -2}, {-1.5, 0.01, -2}, {-2, 0.01, -1}, s, {0, 0, 0}, {0, 0, 0},
               {0, 0, 0});
    Light on_surface;
    on_surface.type = LightType::point;
    on_surface.position = {0.0f, 0.0f, 0.0f};  // on the ground plane, at a shared vertex
    on_surface.intensity = 5.0f;
    Light hard_spot;
    hard_spot.type = LightType::spot;
    hard_spot.position = {0.0f, 3.0f, 0.0f};
    hard_spot.inner_cone = hard_spot.outer_cone = 0.4f;
    hard_spot.intensity = 10.0f;
    Light sun;
    sun.type = LightType::directional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    scene.lights = {on_surface, hard_spot, sun};
    RenderSettings rs;
    rs.width = 48;
    rs.height = 32;
    rs.spp = 2;
    rs.max_depth = 8;
    for (const glm::vec3 eye : {glm::vec3(0.5f, 1.5f, 4.0f), glm::vec3(0.0f, 1.0f, 0.1f)}) {
        Camera cam;
        cam.position = eye;
        cam.look_at = {0.0f, 0.5f, 0.0f};
        const Image img = test::render_device(scene, cam, rs);
        EXPECT_TRUE(test::all_finite(img));
        EXPECT_TRUE(test::all_finite(render_reference(scene, cam, rs)));
    }
    // Looking straight down with up = the view direction: the fallback up vector.
    Camera down;
    down.position = {0.0f, 5.0f, 0.0f};
    down.look_at = {0.0f, 0.0f, 0.0f};
    down.up = {0.0f, -1.0f, 0.0f};
    EXPECT_TRUE(test::all_finite(test::render_device(scene, down, rs)));
}

TEST(Tracer, RejectsBadInput) {
    const TestScene t = test::shadows_scene();
    Camera same = t.camera;
    same.look_at = same.position;
    EXPECT_THROW(test::render_device(t.scene, same, t.settings), Error);
    RenderSettings bad = t.settings;
    bad.spp = 0;
    EXPECT_THROW(test::render_device(t.scene, t.camera, bad), Error);
    FrameScene broken = t.scene;
    broken.material_ids.back() = 99;
    EXPECT_THROW(test::render_device(broken, t.camera, t.settings), Error);
}

}  // namespace
}  // namespace reel
