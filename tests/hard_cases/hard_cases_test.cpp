// Numerical hard cases as rendered scenes (issue 7): far from the origin and tiny, slivers,
// coplanar overlaps, rays through shared vertices, degenerate triangles mixed into closed
// meshes, a closed mirror box, the camera inside geometry, every triangle at one point and an
// exploding mesh. Each scene is checked for what can go wrong with it: NaN/Inf in the image,
// holes in closed geometry, an invalid BVH, or a picture that disagrees with the
// double-precision reference tracer. The cases already covered elsewhere are not repeated:
// closed meshes at scales 1e-3..1e6 and light leaks (tests/renderer/tracer_robustness_test.cpp),
// glass with total internal reflection at grazing angles and zero-area/zero-normal inputs
// (tests/renderer/tracer_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bvh/builder.h"
#include "bvh/validate.h"
#include "renderer/trace/reference_tracer.h"
#include "renderer/trace/tracer.h"
#include "sequences/sequence.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

// How close the device image must be to the reference: mean absolute error over RGB and the
// fraction of pixels with a channel off by more than `threshold`.
struct Bar {
    double mean_abs;
    double fraction_over;
    double threshold = 0.02;
};
// tests/renderer/tracer_test.cpp's bar for its feature scenes.
constexpr Bar kReferenceBar{1e-3, 1e-3};

void expect_valid_bvh(const std::string& name, const FrameScene& scene) {
    const Bvh bvh = make_builder(kDeviceBuilder, BuildSettings{}, &test::shared_context())
                        ->build(scene.triangles);
    const ValidationReport report = validate(bvh, scene.triangles, BuildSettings{});
    EXPECT_TRUE(report.ok) << name << ": " << to_string(report);
}

// BVH valid, image finite, and within `bar` of the reference tracer. Returns the device image.
Image expect_sound(const std::string& name, const FrameScene& scene, const Camera& camera,
                   const RenderSettings& settings, const Bar& bar) {
    expect_valid_bvh(name, scene);
    const Image device = test::render_device(scene, camera, settings);
    const Image reference = render_reference(scene, camera, settings);
    test::dump_image(device, name + "_device");
    test::dump_image(reference, name + "_reference");
    EXPECT_TRUE(test::all_finite(device)) << name;
    EXPECT_TRUE(test::all_finite(reference)) << name;
    const test::ImageDiff d = test::compare_images(device, reference, bar.threshold);
    EXPECT_LE(d.mean_abs, bar.mean_abs) << name << ": " << test::describe(d);
    EXPECT_LE(d.fraction_over, bar.fraction_over) << name << ": " << test::describe(d);
    return device;
}

int uncovered_pixels(const Image& img) {
    int n = 0;
    for (std::size_t p = 0; p < img.rgba.size(); p += 4) n += img.rgba[p + 3] != 1.0f;
    return n;
}

f32x4 to_f4(glm::dvec3 v) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 0.0f};
}
glm::dvec3 to_d3(const f32x4& v) { return {v.x, v.y, v.z}; }

// The scene scaled by `s` about the origin, then moved by `offset` (in double, rounded once).
// Point and spot intensities scale by s^2 so that the image stays the same.
test::TestScene moved(test::TestScene t, double s, glm::dvec3 offset) {
    auto move = [&](glm::dvec3 p) { return p * s + offset; };
    for (Triangle& tri : t.scene.triangles) {
        tri.v0 = to_f4(move(to_d3(tri.v0)));
        tri.v1 = to_f4(move(to_d3(tri.v1)));
        tri.v2 = to_f4(move(to_d3(tri.v2)));
    }
    for (Light& l : t.scene.lights) {
        l.position = glm::vec3(move(glm::dvec3(l.position)));
        if (l.type != LightType::directional) l.intensity = float(l.intensity * s * s);
    }
    t.camera.position = glm::vec3(move(glm::dvec3(t.camera.position)));
    t.camera.look_at = glm::vec3(move(glm::dvec3(t.camera.look_at)));
    return t;
}

Camera own_camera(const FrameScene& scene) {
    return scene.camera ? *scene.camera : framing_camera(scene.triangles);
}

// The shadows scene (three light types, shadows, Phong) 1e6 units from the origin and at 1e-4
// scale. Far away it is scaled up 100x (10 m -> 1 km): at 1e6 the float spacing is 1/16, so a
// 10 m scene would be quantized into a different picture in both tracers alike, and what is
// tested here is offsets and precision of the hit points, not the scene's own rounding.
// Far from the origin a float hit point is only good to its last ULP (1/16 here), under 1% of
// a pixel of this 96x60 image of a 1 km scene, so the device can match the reference as
// closely as near the origin, provided the secondary-ray offset is sized by that error
// (kernels/trace/offset_ray.h). Measured, with the chapter's fixed 256-ULP offset (16 units):
// 82 pixels (1.4%) over 0.02 along shadow edges, mean 8.8e-4, max 0.19; with the offset from
// the error bound (about 0.2 units): none over 0.02, mean 4.0e-6, max 8.0e-3. The bar: at most
// one pixel over 0.02 and a mean of 2e-5, which also fails a 16-ULP offset (1 unit; measured
// 4 pixels, mean 5.5e-5). The tiny scenes meet tracer_test.cpp's bar.
TEST(HardCases, FarFromOriginAndTinyMatchReference) {
    struct Case {
        const char* name;
        double scale;
        glm::dvec3 offset;
        Bar bar;
    };
    const Case cases[] = {
        {"far_1e6", 100.0, {1e6, -1e6, 1e6}, {2e-5, 1.0 / (96 * 60)}},
        {"tiny_1e-4", 1e-4, {0, 0, 0}, kReferenceBar},
        {"tiny_1e-4_off_origin", 1e-4, {2e-3, 1e-3, -3e-3}, kReferenceBar},
    };
    for (const Case& c : cases) {
        test::TestScene t = moved(test::shadows_scene(), c.scale, c.offset);
        t.settings.width = 96;
        t.settings.height = 60;
        t.settings.spp = 2;
        expect_sound(c.name, t.scene, t.camera, t.settings, c.bar);
    }
}

// Long thin needles (builtin:slivers): most pixels hold a silhouette, so float-vs-double
// decisions at the edges are everywhere; 1% of pixels off by > 0.02 and a mean error of 3e-3
// allow for those (a 96x64 image at 2 spp has 12288 silhouette-dominated samples).
TEST(HardCases, SliversMatchReference) {
    const FrameScene scene = open_sequence("builtin:slivers:n=3000")->evaluate(0.0);
    RenderSettings rs{.width = 96, .height = 64, .spp = 2};
    expect_sound("slivers", scene, own_camera(scene), rs, {3e-3, 0.01});
}

// Two coplanar quads of different colours overlapping (z-fighting), on top of builtin:coplanar's
// random triangles in z = 0: whichever triangle wins a tie, the choice is the same on every
// render (the device builder is deterministic and so is traversal), and no pixel of the overlap is
// a hole.
TEST(HardCases, CoplanarOverlapsAreDeterministic) {
    FrameScene scene = open_sequence("builtin:coplanar:n=2000")->evaluate(0.0);
    test::SceneBuilder b(scene);
    const auto red = b.material(test::diffuse({0.9f, 0.1f, 0.1f}));
    const auto blue = b.material(test::diffuse({0.1f, 0.1f, 0.9f}));
    b.quad({-0.6, -0.6, 0}, {0.4, -0.6, 0}, {0.4, 0.4, 0}, {-0.6, 0.4, 0}, red, 3);
    b.quad({-0.4, -0.4, 0}, {0.6, -0.4, 0}, {0.6, 0.6, 0}, {-0.4, 0.6, 0}, blue, 5);
    b.drop_uvs();
    // The builtin mesh brought no normals; the quads did. Either all triangles have vertex
    // normals or none: drop them (flat shading).
    b.drop_normals();
    scene.lights = {default_light()};
    Camera cam;
    cam.position = {0.3f, -0.4f, 2.0f};
    cam.look_at = {0.0f, 0.0f, 0.0f};
    cam.fov_y = 40.0f;
    RenderSettings rs{.width = 80, .height = 80, .spp = 2};
    expect_valid_bvh("coplanar", scene);
    const Image a = test::render_device(scene, cam, rs);
    const Image b2 = test::render_device(scene, cam, rs);  // fresh builder and tracer
    ASSERT_TRUE(test::all_finite(a));
    EXPECT_EQ(a.rgba, b2.rgba) << "two renders of the same coplanar scene differ";
    // The overlap [-0.4, 0.4]^2 seen from 2 units away covers the centre of the image.
    for (int y = 30; y < 50; ++y)
        for (int x = 30; x < 50; ++x)
            EXPECT_EQ(a.rgba[4 * (y * rs.width + x) + 3], 1.0f) << "hole at " << x << ", " << y;
}

// A closed bipyramid of `sides` triangles around each apex, seen along its axis: the centre
// pixel's ray (odd image size, 1 spp) goes exactly through the apex shared by `sides`
// triangles, and the image diagonals run along edges when sides is a multiple of 8. Emission
// only, so a hit pixel is exactly 1 and a hole is alpha < 1.
TEST(HardCases, RaysThroughSharedVerticesFindNoHoles) {
    for (const int sides : {8, 64, 257}) {
        FrameScene scene;
        test::SceneBuilder b(scene);
        Material m = test::diffuse({0, 0, 0});
        m.emission = {1, 1, 1};
        const auto id = b.material(m);
        const glm::dvec3 top{0, 0, 1}, bottom{0, 0, -1};
        for (int i = 0; i < sides; ++i) {
            const double a0 = 2 * std::numbers::pi * i / sides,
                         a1 = 2 * std::numbers::pi * ((i + 1) % sides) / sides;
            const glm::dvec3 p0{std::cos(a0), std::sin(a0), 0}, p1{std::cos(a1), std::sin(a1), 0};
            b.flat_triangle(p0, p1, top, id);
            b.flat_triangle(p1, p0, bottom, id);
        }
        b.drop_normals();
        b.drop_uvs();
        RenderSettings rs{.width = 63, .height = 63, .spp = 1, .max_depth = 0, .ambient = 0.0f};
        Camera cam;
        cam.position = {0.0f, 0.0f, 3.0f};
        cam.look_at = {0.0f, 0.0f, 0.0f};
        cam.fov_y = 25.0f;
        expect_valid_bvh("bipyramid", scene);
        const Image img = test::render_device(scene, cam, rs);
        ASSERT_TRUE(test::all_finite(img));
        EXPECT_EQ(img.rgba[4 * (31 * 63 + 31) + 3], 1.0f) << sides << " sides: apex pixel";
        // The image corners look at the upper pyramid at radius 0.91 < cos(pi / 8), the
        // octagon's inradius: every pixel must hit.
        EXPECT_EQ(uncovered_pixels(img), 0) << sides << " sides";
    }
}

// Degenerate triangles (repeated vertices, collinear, all at one point, some lying on the
// surface) mixed between the triangles of a closed emissive sphere seen from inside: they are
// never hit, so the image is exactly the clean sphere's (every pixel 1, no holes), and the
// BVH stays valid. builtin:degenerate-mix is the same idea as a soup, against the reference.
TEST(HardCases, DegenerateTrianglesMixedInAreIgnored) {
    FrameScene clean;
    test::SceneBuilder cb(clean);
    Material m = test::diffuse({0, 0, 0});
    m.emission = {1, 1, 1};
    cb.sphere(glm::dvec3(0.0), 1.0, 32, 16, cb.material(m));
    cb.drop_normals();
    cb.drop_uvs();
    FrameScene mixed = clean;
    mixed.triangles.clear();
    mixed.material_ids.clear();
    std::mt19937 rng(7);
    for (const Triangle& t : clean.triangles) {
        mixed.triangles.push_back(t);
        mixed.material_ids.push_back(0);
        switch (rng() % 4) {
            case 0:
                mixed.triangles.push_back({t.v0, t.v0, t.v1});
                break;  // repeated vertex
            case 1:
                mixed.triangles.push_back({t.v0, t.v0, t.v0});
                break;  // one point
            case 2: {   // collinear: v0, the midpoint of v0-v1, v1
                const f32x4 mid = {(t.v0.x + t.v1.x) / 2, (t.v0.y + t.v1.y) / 2,
                                   (t.v0.z + t.v1.z) / 2, 0.0f};
                mixed.triangles.push_back({t.v0, mid, t.v1});
                break;
            }
            default:
                continue;
        }
        mixed.material_ids.push_back(0);
    }
    RenderSettings rs{.width = 64, .height = 64, .spp = 2, .max_depth = 0, .ambient = 0.0f};
    Camera cam;
    cam.position = {0.1f, 0.2f, -0.3f};
    cam.look_at = {1.0f, 0.1f, 0.4f};
    cam.fov_y = 90.0f;
    expect_valid_bvh("degenerate_mixed", mixed);
    const Image img = test::render_device(mixed, cam, rs);
    ASSERT_TRUE(test::all_finite(img));
    EXPECT_EQ(uncovered_pixels(img), 0);
    EXPECT_EQ(img.rgba, test::render_device(clean, cam, rs).rgba);

    const FrameScene soup = open_sequence("builtin:degenerate-mix:n=3000")->evaluate(0.0);
    rs.max_depth = 4;
    rs.ambient = 0.03f;
    expect_sound("degenerate_mix", soup, own_camera(soup), rs, {3e-3, 0.01});
}

// A closed box of perfect mirrors with the camera and a point light inside: every ray
// reflects until max_depth, so the secondary rays number exactly primary * max_depth (none
// escapes through an edge), the render terminates, and it matches the reference.
TEST(HardCases, MirrorBoxStopsAtMaxDepth) {
    FrameScene scene;
    test::SceneBuilder b(scene);
    Material mirror = test::diffuse({0.6f, 0.7f, 0.8f});
    mirror.mirror = 0.8f;  // partly diffuse, so the bounces show in the image
    b.box(glm::dvec3(0.0), glm::dvec3(1.0, 0.7, 1.3), 0.2, b.material(mirror), 3);
    b.drop_uvs();
    Light lamp;
    lamp.position = {0.3f, 0.4f, -0.2f};
    lamp.intensity = 2.0f;
    scene.lights = {lamp};
    Camera cam;
    cam.position = {-0.2f, -0.1f, 0.5f};
    cam.look_at = {0.5f, 0.2f, -1.0f};
    cam.fov_y = 70.0f;
    RenderSettings rs{.width = 48, .height = 32, .spp = 1};
    for (const int depth : {1, 6, 16}) {
        rs.max_depth = depth;
        TraceStats stats;
        const Image img = test::render_device(scene, cam, rs, &stats);
        ASSERT_TRUE(test::all_finite(img));
        EXPECT_EQ(uncovered_pixels(img), 0);
        EXPECT_EQ(stats.secondary_rays, stats.primary_rays * depth) << "max_depth " << depth;
    }
    rs.max_depth = 6;
    expect_sound("mirror_box", scene, cam, rs, kReferenceBar);
}

// The camera inside a shaded, lit box of the shadows scene: it sees the inside of the faces
// (back faces, shadowed by the box itself from every light).
TEST(HardCases, CameraInsideGeometryMatchesReference) {
    test::TestScene t = test::shadows_scene();
    t.camera.position = {-0.8f, 0.7f, 0.3f};  // inside the red box
    t.camera.look_at = {1.3f, 0.5f, -0.7f};
    t.camera.fov_y = 80.0f;
    t.settings.width = 64;
    t.settings.height = 40;
    const Image img = expect_sound("camera_inside", t.scene, t.camera, t.settings, kReferenceBar);
    EXPECT_EQ(uncovered_pixels(img), 0);
}

// Every triangle at one point (builtin:one-point): a valid BVH and an image of background
// only (zero-area triangles are never hit), alpha 0 everywhere.
TEST(HardCases, AllTrianglesAtOnePointShowBackground) {
    const FrameScene scene = open_sequence("builtin:one-point:n=5000")->evaluate(0.0);
    RenderSettings rs{.width = 32, .height = 24, .spp = 1};
    expect_valid_bvh("one_point", scene);
    const Image img = test::render_device(scene, own_camera(scene), rs);
    ASSERT_TRUE(test::all_finite(img));
    EXPECT_EQ(uncovered_pixels(img), rs.width * rs.height);
    for (std::size_t p = 0; p < img.rgba.size(); p += 4)
        EXPECT_EQ(img.rgba[p], rs.background.r) << "pixel " << p / 4;
}

// builtin:explode, whose bounds grow by 1e6 over its first second: valid BVH, finite image
// and agreement with the reference at the start, halfway and at the full 1e6 growth.
TEST(HardCases, ExplodingMeshStaysSoundAsBoundsGrowByAMillion) {
    const auto clip = open_sequence("builtin:explode:n=3000");
    RenderSettings rs{.width = 80, .height = 48, .spp = 2};
    for (const double t : {0.0, 0.5, 1.0}) {
        const FrameScene scene = clip->evaluate(t);
        expect_sound("explode_t" + std::to_string(t), scene, own_camera(scene), rs, {3e-3, 0.01});
    }
}

}  // namespace
}  // namespace reel
