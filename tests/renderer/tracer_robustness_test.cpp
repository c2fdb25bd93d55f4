// Numerical robustness of the device tracer: watertight intersection (no background seen
// through shared edges, no light leaking through closed walls) and no self-shadowing acne,
// at scene scales from 1e-3 to 1e6.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "renderer/trace/tracer.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

const double kScales[] = {1e-3, 1.0, 1e3, 1e6};

struct View {
    const char* name;
    glm::dvec3 eye, look_at, up;
    float fov_y;
    int width, height;
};

// Emission only, no lights: a hit pixel is exactly (1, 1, 1), alpha 1.
FrameScene emissive_scene(bool sphere, double s) {
    FrameScene scene;
    test::SceneBuilder b(scene);
    Material m = test::diffuse({0, 0, 0});
    m.emission = {1, 1, 1};
    const auto id = b.material(m);
    if (sphere)
        b.sphere(glm::dvec3(0.0), s, 48, 24, id);
    else
        b.box(glm::dvec3(0.0), glm::dvec3(s), 0.0, id, 7);
    b.drop_uvs();
    return scene;
}

int uncovered_pixels(const Image& img) {
    int n = 0;
    for (std::size_t p = 0; p < img.rgba.size(); p += 4) n += img.rgba[p + 3] != 1.0f;
    return n;
}

Camera camera_for(const View& v, double s) {
    Camera c;
    c.position = glm::vec3(v.eye * s);
    c.look_at = glm::vec3(v.look_at * s);
    c.up = glm::vec3(v.up);
    c.fov_y = v.fov_y;
    return c;
}

// Every view lies inside the object or sees only the object, so any background pixel is a
// ray that slipped through a shared edge or vertex. The centred views put the image diagonal
// exactly onto edges (pixel (i, i) of a square image gives a ray with x = -y).
TEST(TracerRobustness, ClosedMeshesShowNoBackgroundAtAnyScale) {
    const View sphere_views[] = {
        {"inside, at the centre, towards the pole", {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 100, 65, 65},
        {"inside, off-centre, towards the seam",
         {0.2, 0.1, -0.3},
         {1, -0.2, 0.01},
         {0, 1, 0},
         70,
         96,
         64},
        {"outside, above the pole", {0.01, 1.6, 0.02}, {0, 0, 0}, {0, 0, 1}, 36, 96, 64},
        {"outside, at the seam", {1.55, 0.3, 0.0}, {0, 0, 0}, {0, 1, 0}, 36, 96, 64},
    };
    const View box_views[] = {
        {"inside, at the centre, along +z", {0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 90, 64, 64},
        {"inside, at the centre, into a corner", {0, 0, 0}, {1, 1, 1}, {0, 1, 0}, 100, 65, 65},
        {"inside, off-centre", {-0.3, 0.2, 0.4}, {1, -0.5, 0.3}, {0, 1, 0}, 80, 96, 64},
        {"outside, towards a corner", {1.25, 1.25, 1.25}, {0, 0, 0}, {0, 1, 0}, 30, 96, 64},
    };
    RenderSettings rs{.spp = 1, .max_depth = 0, .background = {1.0f, 0.0f, 1.0f}, .ambient = 0.0f};
    Tracer tracer(test::shared_context());
    for (const bool sphere : {true, false}) {
        for (const double s : kScales) {
            const FrameScene scene = emissive_scene(sphere, s);
            for (const View& v :
                 sphere ? std::span<const View>(sphere_views) : std::span<const View>(box_views)) {
                rs.width = v.width;
                rs.height = v.height;
                const Image img =
                    test::render_device(scene, camera_for(v, s), rs, nullptr, &tracer);
                ASSERT_TRUE(test::all_finite(img));
                EXPECT_EQ(uncovered_pixels(img), 0)
                    << (sphere ? "sphere, " : "box, ") << v.name << ", scale " << s;
            }
        }
    }
}

// A closed box lit from outside: from inside, no shadow ray may escape through the walls'
// shared edges, so every pixel is exactly ambient * albedo.
TEST(TracerRobustness, NoLightLeaksIntoAClosedBox) {
    RenderSettings rs{.width = 65, .height = 65, .spp = 1, .max_depth = 0, .ambient = 0.25f};
    Tracer tracer(test::shared_context());
    for (const double s : kScales) {
        FrameScene scene;
        test::SceneBuilder b(scene);
        const auto id = b.material(test::diffuse({0.8f, 0.8f, 0.8f}));
        b.box(glm::dvec3(0.0), glm::dvec3(s), 0.0, id, 5);
        b.drop_normals();
        b.drop_uvs();
        scene.lights = {test::point_light(glm::vec3(glm::dvec3(3.0, 2.0, 2.5) * s),
                                          static_cast<float>(1e3 * s * s)),
                        test::sun_light({-1.0f, -0.8f, -0.6f}, 50.0f)};
        // Looking at the walls that face the light from inside: their shadow rays all have to
        // cross the near walls.
        const View views[] = {
            {"towards -x-y-z", {0, 0, 0}, {-1, -1, -1}, {0, 1, 0}, 110, 65, 65},
            {"towards -z", {0.1, -0.2, 0.3}, {0, 0, -1}, {0, 1, 0}, 100, 65, 65},
        };
        for (const View& v : views) {
            const Image img = test::render_device(scene, camera_for(v, s), rs, nullptr, &tracer);
            int lit = 0;
            for (std::size_t p = 0; p < img.rgba.size(); p += 4)
                lit += std::abs(img.rgba[p] - 0.2f) > 1e-5f || img.rgba[p + 3] != 1.0f;
            EXPECT_EQ(lit, 0) << v.name << ", scale " << s;
        }
    }
}

// A finely tessellated, slightly tilted plane under a directional light at a grazing angle:
// every pixel must get exactly the analytic Lambert value (acne would show as dark pixels).
// Both a plane through the origin (where the offset is set by the triangles' size alone) and
// one far from it (where the hit point's ULPs add to it; offset_ray.h).
TEST(TracerRobustness, NoShadowAcneAtGrazingLight) {
    RenderSettings rs{.width = 96, .height = 64, .spp = 1, .max_depth = 0, .ambient = 0.0f};
    Tracer tracer(test::shared_context());
    const glm::dvec3 normal = glm::normalize(glm::dvec3(0.08, 1.0, -0.05));
    const glm::dvec3 t1 = glm::normalize(glm::cross(normal, glm::dvec3(0, 0, 1)));
    const glm::dvec3 t2 = glm::cross(t1, normal);  // (t2, t1) is counter-clockwise around n
    for (const double elevation_deg : {2.0, 0.5}) {
        // Light direction: mostly along the plane, elevation_deg above it.
        const double e = elevation_deg * std::numbers::pi / 180.0;
        const glm::dvec3 to_light =
            std::cos(e) * glm::normalize(t1 + 0.4 * t2) + std::sin(e) * normal;
        for (const double s : kScales) {
            for (const glm::dvec3 offset : {glm::dvec3(0.0), glm::dvec3(3.3, 1.7, -2.1)}) {
                const glm::dvec3 c = offset * s;
                FrameScene scene;
                test::SceneBuilder b(scene);
                const auto id = b.material(test::diffuse({0.8f, 0.8f, 0.8f}));
                const double h = 5.0 * s;
                b.quad(c - h * t2 - h * t1, c + h * t2 - h * t1, c + h * t2 + h * t1,
                       c - h * t2 + h * t1, id, 16);
                b.drop_normals();
                b.drop_uvs();
                // The quad's winding must face the light side.
                const Triangle& tri = scene.triangles[0];
                const glm::dvec3 n = glm::cross(
                    glm::dvec3(tri.v1.x - tri.v0.x, tri.v1.y - tri.v0.y, tri.v1.z - tri.v0.z),
                    glm::dvec3(tri.v2.x - tri.v0.x, tri.v2.y - tri.v0.y, tri.v2.z - tri.v0.z));
                ASSERT_GT(glm::dot(n, normal), 0.0);
                Light sun;
                sun.type = LightType::directional;
                sun.direction = glm::vec3(-to_light);
                sun.intensity = static_cast<float>(0.5 / (0.8 / std::numbers::pi * std::sin(e)));
                scene.lights = {sun};
                // The camera looks down on the plane at about 25 degrees.
                Camera cam;
                cam.position = glm::vec3(c + s * (2.0 * normal + 4.0 * t2));
                cam.look_at = glm::vec3(c - s * t2);
                cam.up = glm::vec3(normal);
                cam.fov_y = 40.0f;
                const Image img = test::render_device(scene, cam, rs, nullptr, &tracer);
                // Analytic: albedo / pi * E * cos(angle to the normal), with the light's
                // float direction as the kernel receives it.
                const glm::dvec3 l = -glm::normalize(glm::dvec3(sun.direction));
                const double expect = 0.8 / std::numbers::pi * sun.intensity * glm::dot(normal, l);
                int seen = 0, off = 0;
                for (std::size_t p = 0; p < img.rgba.size(); p += 4) {
                    if (img.rgba[p + 3] != 1.0f) continue;
                    ++seen;
                    off += std::abs(img.rgba[p] - expect) > 2e-3 * expect;
                }
                EXPECT_GT(seen, rs.width * rs.height / 2);
                EXPECT_EQ(off, 0) << "elevation " << elevation_deg << " deg, scale " << s
                                  << ", offset " << offset.x << " (expect " << expect << ")";
            }
        }
    }
}

}  // namespace
}  // namespace reel
