#include "tests/support/renderer_fixtures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>

#include "bvh/builder.h"

namespace reel::test {
namespace {

f32x4 to_f4(glm::dvec3 v) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 0.0f};
}

glm::dvec3 rotate_y(glm::dvec3 v, double yaw) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Where a reference scene is seen from and how it is rendered. All three render 128 x 80 at
// 4 spp (small on purpose, see the header), so only these differ.
struct View {
    glm::vec3 position;
    glm::vec3 look_at;
    float fov_y;
    int max_depth;
    float ambient;
    glm::vec3 background;
};

void set_view(TestScene& t, const View& v) {
    t.camera.position = v.position;
    t.camera.look_at = v.look_at;
    t.camera.fov_y = v.fov_y;
    t.settings.width = 128;
    t.settings.height = 80;
    t.settings.spp = 4;
    t.settings.max_depth = v.max_depth;
    t.settings.ambient = v.ambient;
    t.settings.background = v.background;
}

// A 4 x 4 RGBA texture of distinct colours (bilinear filtering shows between them).
Texture tile_texture(bool repeat) {
    Texture t;
    t.width = 4;
    t.height = 4;
    t.repeat_s = t.repeat_t = repeat;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool light = (x + y) % 2 == 0;
            t.rgba.insert(t.rgba.end(), {light ? 0.95f : 0.2f + 0.2f * x, 0.3f + 0.15f * y,
                                         light ? 0.9f : 0.25f, 1.0f});
        }
    return t;
}

}  // namespace

Light point_light(glm::vec3 position, float intensity, glm::vec3 color) {
    Light l;
    l.type = LightType::point;
    l.position = position;
    l.intensity = intensity;
    l.color = color;
    return l;
}

Light sun_light(glm::vec3 toward, float intensity) {
    Light l;
    l.type = LightType::directional;
    l.direction = glm::normalize(toward);
    l.intensity = intensity;
    return l;
}

Material diffuse(glm::vec3 colour) {
    Material m;
    m.base_color = colour;
    return m;
}

std::uint32_t SceneBuilder::material(const Material& m) {
    scene_.materials.push_back(m);
    return static_cast<std::uint32_t>(scene_.materials.size() - 1);
}

void SceneBuilder::triangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, std::uint32_t material,
                            glm::dvec3 na, glm::dvec3 nb, glm::dvec3 nc, glm::dvec2 ta,
                            glm::dvec2 tb, glm::dvec2 tc) {
    scene_.triangles.push_back({to_f4(a), to_f4(b), to_f4(c)});
    scene_.material_ids.push_back(material);
    scene_.normals.insert(scene_.normals.end(), {glm::vec3(na), glm::vec3(nb), glm::vec3(nc)});
    scene_.uvs.insert(scene_.uvs.end(), {glm::vec2(ta), glm::vec2(tb), glm::vec2(tc)});
}

void SceneBuilder::flat_triangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, std::uint32_t material) {
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    triangle(a, b, c, material, n, n, n);
}

void SceneBuilder::quad(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d,
                        std::uint32_t material, int cells, double uv_scale, int checker_material) {
    auto point = [&](int i, int j) {
        const double s = double(i) / cells, t = double(j) / cells;
        return (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
    };
    auto uv = [&](int i, int j) { return glm::dvec2(i, j) * (uv_scale / cells); };
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            const std::uint32_t m = checker_material >= 0 && (i + j) % 2
                                        ? static_cast<std::uint32_t>(checker_material)
                                        : material;
            const glm::dvec3 p00 = point(i, j), p10 = point(i + 1, j), p11 = point(i + 1, j + 1),
                             p01 = point(i, j + 1);
            const glm::dvec3 n = glm::normalize(glm::cross(p10 - p00, p11 - p00));
            triangle(p00, p10, p11, m, n, n, n, uv(i, j), uv(i + 1, j), uv(i + 1, j + 1));
            triangle(p00, p11, p01, m, n, n, n, uv(i, j), uv(i + 1, j + 1), uv(i, j + 1));
        }
    }
}

void SceneBuilder::box(glm::dvec3 centre, glm::dvec3 half, double yaw, std::uint32_t material,
                       int cells, double uv_scale) {
    const glm::dvec3 x{half.x, 0, 0}, y{0, half.y, 0}, z{0, 0, half.z};
    // (normal, u, v) with u x v along the outward normal.
    const glm::dvec3 faces[6][3] = {{x, y, z},  {-x, z, y}, {y, z, x},
                                    {-y, x, z}, {z, x, y},  {-z, y, x}};
    for (const auto& f : faces) {
        auto p = [&](double s, double t) {
            return centre + rotate_y(f[0] + s * f[1] + t * f[2], yaw);
        };
        quad(p(-1, -1), p(1, -1), p(1, 1), p(-1, 1), material, cells, uv_scale);
    }
}

void SceneBuilder::sphere(glm::dvec3 centre, double radius, int slices, int stacks,
                          std::uint32_t material) {
    // Shared vertices are computed by one function of (i, j), so neighbouring triangles get
    // bit-identical positions (the poles and the seam included).
    auto dir = [&](int i, int j) {
        if (j == 0) return glm::dvec3(0, 1, 0);
        if (j == stacks) return glm::dvec3(0, -1, 0);
        const double theta = std::numbers::pi * j / stacks,
                     phi = 2.0 * std::numbers::pi * (i % slices) / slices;
        return glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                          std::sin(theta) * std::sin(phi));
    };
    auto uv = [&](int i, int j) { return glm::dvec2(double(i) / slices, double(j) / stacks); };
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const glm::dvec3 n00 = dir(i, j), n10 = dir(i + 1, j), n11 = dir(i + 1, j + 1),
                             n01 = dir(i, j + 1);
            if (j > 0)
                triangle(centre + radius * n00, centre + radius * n10, centre + radius * n11,
                         material, n00, n10, n11, uv(i, j), uv(i + 1, j), uv(i + 1, j + 1));
            if (j < stacks - 1)
                triangle(centre + radius * n00, centre + radius * n11, centre + radius * n01,
                         material, n00, n11, n01, uv(i, j), uv(i + 1, j + 1), uv(i, j + 1));
        }
    }
}

DeviceScene build_on_device(const std::vector<Triangle>& triangles, const std::string& builder,
                            const BuildSettings& settings) {
    ClContext& cl = shared_context();
    const int n = static_cast<int>(triangles.size());
    DeviceScene d;
    d.triangles = cl.buffer(std::max(n, 1) * sizeof(Triangle), CL_MEM_READ_ONLY);
    if (n > 0)
        check_cl(cl.queue().enqueueWriteBuffer(d.triangles, CL_TRUE, 0, n * sizeof(Triangle),
                                               triangles.data()),
                 "clEnqueueWriteBuffer(test triangles)");
    d.builder = make_device_builder(builder, settings, cl);
    d.bvh = d.builder->build({d.triangles, n, triangles});
    return d;
}

Image render_device(const FrameScene& scene, const Camera& camera, const RenderSettings& settings,
                    TraceStats* stats, Tracer* tracer) {
    const DeviceScene d = build_on_device(scene.triangles);
    if (tracer) return tracer->render(scene, d.triangles, d.bvh, camera, settings, stats);
    Tracer local(shared_context());
    return local.render(scene, d.triangles, d.bvh, camera, settings, stats);
}

ImageDiff compare_images(const Image& a, const Image& b, double threshold) {
    ImageDiff d;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    if (a.width != b.width || a.height != b.height || pixels == 0) {
        d.mean_abs = d.max_abs = 1e30;
        d.pixels_over = static_cast<int>(pixels);
        d.fraction_over = 1;
        return d;
    }
    double sum = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
            const double e = std::abs(double(a.rgba[4 * p + c]) - double(b.rgba[4 * p + c]));
            sum += e;
            worst = std::max(worst, e);
        }
        d.max_abs = std::max(d.max_abs, worst);
        if (!(worst <= threshold)) ++d.pixels_over;
    }
    d.mean_abs = sum / (3.0 * pixels);
    d.fraction_over = double(d.pixels_over) / pixels;
    return d;
}

std::string describe(const ImageDiff& d) {
    char text[160];
    std::snprintf(text, sizeof text, "mean abs %.3g, max abs %.3g, %d pixels (%.3g%%) over",
                  d.mean_abs, d.max_abs, d.pixels_over, 100.0 * d.fraction_over);
    return text;
}

bool all_finite(const Image& image) {
    return std::all_of(image.rgba.begin(), image.rgba.end(),
                       [](float v) { return std::isfinite(v); });
}

void dump_image(const Image& image, const std::string& name) {
    const char* dir = std::getenv("REEL_TEST_DUMP_DIR");
    if (!dir || !*dir) return;
    std::ofstream out(std::string(dir) + "/" + name + ".pfm", std::ios::binary);
    out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
    // PFM rows run bottom to top, little-endian floats.
    for (int y = image.height - 1; y >= 0; --y)
        for (int x = 0; x < image.width; ++x)
            out.write(reinterpret_cast<const char*>(
                          &image.rgba[4 * (static_cast<std::size_t>(y) * image.width + x)]),
                      3 * sizeof(float));
}

TestScene shadows_scene() {
    TestScene t;
    SceneBuilder b(t.scene);
    const auto ground = b.material(diffuse({0.7f, 0.7f, 0.68f}));
    Material red = diffuse({0.75f, 0.2f, 0.1f});
    red.specular = 0.4f;
    red.shininess = 40.0f;
    const auto box_a = b.material(red);
    const auto box_b = b.material(diffuse({0.15f, 0.3f, 0.8f}));
    b.quad({-5, 0, 5}, {5, 0, 5}, {5, 0, -5}, {-5, 0, -5}, ground, 8);
    b.box({-0.8, 0.61, 0.3}, {0.6, 0.6, 0.6}, radians(30), box_a);
    b.box({1.3, 0.51, -0.7}, {0.25, 0.5, 0.25}, radians(-20), box_b);
    b.drop_normals();
    b.drop_uvs();

    const Light point = point_light({2.2f, 3.5f, 2.4f}, 14.0f, {1.0f, 0.9f, 0.8f});
    Light spot;
    spot.type = LightType::spot;
    spot.position = {-2.5f, 4.0f, -1.5f};
    spot.direction = glm::normalize(glm::vec3(0.3f, 0.0f, 0.2f) - spot.position);
    spot.intensity = 30.0f;
    spot.inner_cone = static_cast<float>(radians(12));
    spot.outer_cone = static_cast<float>(radians(22));
    spot.color = {0.6f, 0.8f, 1.0f};
    t.scene.lights = {point, spot, sun_light({-0.4f, -1.0f, -0.55f}, 0.9f)};

    set_view(t, {.position = {0.35f, 3.1f, 6.4f},
                 .look_at = {0.0f, 0.4f, 0.0f},
                 .fov_y = 42.0f,
                 .max_depth = 4,
                 .ambient = 0.05f,
                 .background = {0.1f, 0.12f, 0.2f}});
    return t;
}

TestScene mirror_scene() {
    TestScene t;
    SceneBuilder b(t.scene);
    const auto light_tile = b.material(diffuse({0.8f, 0.8f, 0.78f}));
    const auto dark_tile = b.material(diffuse({0.1f, 0.12f, 0.15f}));
    Material chrome = diffuse({0.95f, 0.95f, 0.95f});
    chrome.mirror = 0.9f;
    chrome.specular = 0.5f;
    chrome.shininess = 80.0f;
    const auto sphere = b.material(chrome);
    Material flat_mirror = diffuse({0.9f, 0.95f, 1.0f});
    flat_mirror.mirror = 1.0f;
    const auto wall = b.material(flat_mirror);
    Material textured = diffuse({1.0f, 1.0f, 1.0f});
    textured.base_color_texture = 0;
    const auto tex_repeat = b.material(textured);
    textured.base_color_texture = 1;
    textured.base_color = {0.9f, 1.0f, 0.8f};
    const auto tex_clamp = b.material(textured);
    const auto green = b.material(diffuse({0.2f, 0.75f, 0.25f}));
    t.scene.textures = {std::make_shared<const Texture>(tile_texture(true)),
                        std::make_shared<const Texture>(tile_texture(false))};

    b.quad({-6, 0, 6}, {6, 0, 6}, {6, 0, -6}, {-6, 0, -6}, light_tile, 10, 1.0, dark_tile);
    b.sphere({0.0, 1.01, 0.0}, 1.0, 32, 16, sphere);
    // A planar mirror behind, tilted towards the camera: sphere-mirror interreflections.
    b.quad({-3.5, 0.0, -3.0}, {3.5, 0.0, -3.0}, {3.5, 3.0, -3.8}, {-3.5, 3.0, -3.8}, wall, 2);
    b.box({-2.2, 0.51, -0.8}, {0.5, 0.5, 0.5}, radians(25), tex_repeat, 1, 2.5);
    b.box({2.0, 0.41, 1.0}, {0.4, 0.4, 0.4}, radians(-35), tex_clamp, 1, 1.6);
    b.box({0.6, 0.31, -2.2}, {0.3, 0.3, 0.3}, radians(10), green);

    t.scene.lights = {point_light({3.0f, 5.0f, 3.0f}, 45.0f),
                      sun_light({0.5f, -1.0f, -0.3f}, 0.8f)};

    set_view(t, {.position = {0.6f, 2.3f, 6.2f},
                 .look_at = {0.0f, 0.9f, 0.0f},
                 .fov_y = 45.0f,
                 .max_depth = 5,
                 .ambient = 0.04f,
                 .background = {0.3f, 0.4f, 0.6f}});
    return t;
}

TestScene glass_scene() {
    TestScene t;
    SceneBuilder b(t.scene);
    const auto light_tile = b.material(diffuse({0.85f, 0.85f, 0.8f}));
    const auto dark_tile = b.material(diffuse({0.1f, 0.1f, 0.3f}));
    Material glass = diffuse({1.0f, 1.0f, 1.0f});
    glass.transmission = 1.0f;
    glass.ior = 1.5f;
    const auto sphere = b.material(glass);
    glass.base_color = {0.85f, 1.0f, 0.9f};
    glass.ior = 1.6f;
    glass.specular = 0.6f;
    glass.shininess = 120.0f;
    const auto cube = b.material(glass);
    const auto orange = b.material(diffuse({0.9f, 0.45f, 0.1f}));
    Material lamp = diffuse({1.0f, 0.8f, 0.5f});
    lamp.emission = {2.5f, 1.6f, 0.6f};
    const auto emissive = b.material(lamp);

    b.quad({-8, 0, 8}, {8, 0, 8}, {8, 0, -8}, {-8, 0, -8}, light_tile, 16, 1.0, dark_tile);
    b.sphere({-1.1, 0.91, 0.2}, 0.9, 32, 16, sphere);
    // A glass cube turned 40 degrees: rays entering its top at grazing angles meet the side
    // faces beyond the critical angle (total internal reflection).
    b.box({1.25, 0.62, 0.3}, {0.6, 0.6, 0.6}, radians(40), cube);
    b.box({0.2, 0.35, -2.0}, {1.8, 0.35, 0.25}, 0.0, orange);
    b.box({-2.6, 0.21, -0.6}, {0.2, 0.2, 0.2}, radians(15), emissive);

    t.scene.lights = {point_light({-2.0f, 4.5f, 3.5f}, 40.0f),
                      sun_light({0.3f, -1.0f, -0.6f}, 0.7f)};

    // Low and close: the glass is seen at grazing angles.
    set_view(t, {.position = {0.3f, 1.35f, 4.6f},
                 .look_at = {0.1f, 0.6f, 0.0f},
                 .fov_y = 48.0f,
                 .max_depth = 6,
                 .ambient = 0.05f,
                 .background = {0.5f, 0.6f, 0.75f}});
    return t;
}

}  // namespace reel::test
