#include "sequences/procedural_clips.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <glm/glm.hpp>
#include <numbers>
#include <utility>

#include "kernels/host/error.h"
#include "sequences/hard_case_clips.h"

namespace reel {
namespace {

constexpr char kPrefix[] = "builtin:";

// ---- Geometry helpers -----------------------------------------------------------------------

struct SurfacePoint {
    glm::dvec3 position;
    glm::dvec3 normal;  // unit, outward
};

// Appends triangles with per-vertex normals to a FrameScene, dropping zero-area ones (the
// collapsed quads at the poles of a parametric sphere) and orienting each triangle so that its
// geometric normal agrees with the shading normals (counter-clockwise seen from outside).
class MeshWriter {
  public:
    explicit MeshWriter(FrameScene& scene) : scene_(scene) {}

    void triangle(const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c,
                  std::uint32_t material) {
        const glm::dvec3 n = glm::cross(b.position - a.position, c.position - a.position);
        if (!(glm::dot(n, n) > 0.0)) return;
        const bool flip = glm::dot(n, a.normal + b.normal + c.normal) < 0.0;
        const SurfacePoint& second = flip ? c : b;
        const SurfacePoint& third = flip ? b : c;
        scene_.triangles.push_back(
            {to_f32x4(a.position), to_f32x4(second.position), to_f32x4(third.position)});
        for (const SurfacePoint* p : {&a, &second, &third})
            scene_.normals.push_back(glm::vec3(glm::normalize(p->normal)));
        scene_.material_ids.push_back(material);
    }

    // A (nu x nv)-quad grid over u, v in [0, 1], evaluated by `surface(u, v)`. A wrapped
    // direction reuses the first row's points as the last, so the seam has exactly shared
    // vertices (watertight) rather than ones that differ by the rounding of sin(2 pi).
    void grid(int nu, int nv, bool wrap_u, bool wrap_v,
              const std::function<SurfacePoint(double, double)>& surface, std::uint32_t material) {
        std::vector<SurfacePoint> points;
        points.reserve(static_cast<std::size_t>(nu + 1) * (nv + 1));
        for (int j = 0; j <= nv; ++j)
            for (int i = 0; i <= nu; ++i)
                points.push_back(surface(static_cast<double>(i) / nu, static_cast<double>(j) / nv));
        auto at = [&](int i, int j) -> const SurfacePoint& {
            if (wrap_u && i == nu) i = 0;
            if (wrap_v && j == nv) j = 0;
            return points[j * (nu + 1) + i];
        };
        for (int j = 0; j < nv; ++j) {
            for (int i = 0; i < nu; ++i) {
                triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1), material);
                triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1), material);
            }
        }
    }

  private:
    static f32x4 to_f32x4(const glm::dvec3& p) {
        return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), 0.0f};
    }
    FrameScene& scene_;
};

glm::dvec3 rotate_y(const glm::dvec3& p, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.x + s * p.z, p.y, -s * p.x + c * p.z};
}

glm::dvec3 rotate_x(const glm::dvec3& p, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}

void sphere(MeshWriter& out, const glm::dvec3& centre, double radius, int segments, int rows,
            std::uint32_t material) {
    out.grid(
        segments, rows, true, false,
        [&](double u, double v) {
            const double phi = 2.0 * std::numbers::pi * u, theta = std::numbers::pi * v;
            // Exact poles: the collapsed triangles there then have zero area and are dropped.
            const double ring = (v == 0.0 || v == 1.0) ? 0.0 : std::sin(theta);
            const glm::dvec3 n{ring * std::cos(phi), v == 1.0 ? -1.0 : std::cos(theta),
                               ring * std::sin(phi)};
            return SurfacePoint{centre + radius * n, n};
        },
        material);
}

// A torus around the local y axis, tilted by `tilt` about x, then spun by `spin` about y.
void torus(MeshWriter& out, const glm::dvec3& centre, double major, double minor, double tilt,
           double spin, int segments, int rings, std::uint32_t material) {
    out.grid(
        segments, rings, true, true,
        [&](double u, double v) {
            const double phi = 2.0 * std::numbers::pi * u, theta = 2.0 * std::numbers::pi * v;
            const glm::dvec3 ring{std::cos(phi), 0.0, std::sin(phi)};
            const glm::dvec3 n = std::cos(theta) * ring + glm::dvec3(0.0, std::sin(theta), 0.0);
            const glm::dvec3 p = major * ring + minor * n;
            return SurfacePoint{centre + rotate_y(rotate_x(p, tilt), spin),
                                rotate_y(rotate_x(n, tilt), spin)};
        },
        material);
}

// ---- The demo clip --------------------------------------------------------------------------

enum DemoMaterial : std::uint32_t { kTileLight, kTileDark, kColumn, kMirror, kGlass, kEmissive };

std::vector<Material> demo_materials() {
    std::vector<Material> m(6);
    m[kTileLight].name = "tile_light";
    m[kTileLight].base_color = {0.72f, 0.72f, 0.68f};
    m[kTileDark].name = "tile_dark";
    m[kTileDark].base_color = {0.12f, 0.13f, 0.16f};
    m[kColumn].name = "column";
    m[kColumn].base_color = {0.75f, 0.18f, 0.08f};
    m[kColumn].specular = 0.8f;
    m[kColumn].shininess = 40.0f;
    m[kMirror].name = "mirror";
    m[kMirror].base_color = {0.9f, 0.9f, 0.92f};
    m[kMirror].mirror = 0.92f;
    m[kGlass].name = "glass";
    m[kGlass].base_color = {1.0f, 1.0f, 1.0f};
    m[kGlass].transmission = 1.0f;
    m[kGlass].ior = 1.5f;
    m[kEmissive].name = "lamp";
    m[kEmissive].base_color = {1.0f, 0.6f, 0.2f};
    m[kEmissive].emission = {2.2f, 1.1f, 0.3f};  // orange, bright but not clipped in sRGB
    return m;
}

// The column's surface: a rounded square (superellipse, exponent 4) of half-width ~0.55 swept
// up the y axis, twisted by an angle that grows with height and swings with the phase, and
// bulged by a wave travelling upwards.
glm::dvec3 column_point(double u, double v, double phase) {
    constexpr double kHeight = 2.6, kHalfWidth = 0.55;
    const double a = 2.0 * std::numbers::pi * u;
    const double c = std::cos(a), s = std::sin(a);
    const double r = kHalfWidth / std::pow(std::pow(c * c, 2.0) + std::pow(s * s, 2.0), 0.25);
    const double y = kHeight * v;
    const double twist = phase + 1.6 * std::sin(phase) * v;
    const double bulge = 1.0 + 0.2 * std::sin(2.0 * std::numbers::pi * 1.5 * v - 2.0 * phase) *
                                   std::sin(std::numbers::pi * v);
    return rotate_y({r * bulge * c, y, r * bulge * s}, twist);
}

void column(MeshWriter& out, double phase, int segments, int rings) {
    // Normals by central differences of the analytic surface, in double.
    out.grid(
        segments, rings, true, false,
        [&](double u, double v) {
            constexpr double h = 1e-5;
            const glm::dvec3 p = column_point(u, v, phase);
            const glm::dvec3 du = column_point(u + h, v, phase) - column_point(u - h, v, phase);
            const glm::dvec3 dv = column_point(u, v + h, phase) - column_point(u, v - h, phase);
            return SurfacePoint{p, glm::normalize(glm::cross(dv, du))};
        },
        kColumn);
    // Flat caps as fans around the axis (v = 0 sits on the ground, v = 1 on top).
    for (const double v : {0.0, 1.0}) {
        const glm::dvec3 normal{0.0, v > 0.5 ? 1.0 : -1.0, 0.0};
        const SurfacePoint centre{{0.0, column_point(0.0, v, phase).y, 0.0}, normal};
        for (int i = 0; i < segments; ++i) {
            const SurfacePoint a{column_point(static_cast<double>(i) / segments, v, phase), normal};
            const int next = (i + 1) % segments;  // the seam's exact vertex, as in grid()
            const SurfacePoint b{column_point(static_cast<double>(next) / segments, v, phase),
                                 normal};
            out.triangle(centre, a, b, kColumn);
        }
    }
}

void ground(MeshWriter& out, int tiles, double half_extent) {
    const glm::dvec3 up{0.0, 1.0, 0.0};
    const double size = 2.0 * half_extent / tiles;
    for (int j = 0; j < tiles; ++j) {
        for (int i = 0; i < tiles; ++i) {
            const double x0 = -half_extent + i * size, z0 = -half_extent + j * size;
            const SurfacePoint a{{x0, 0.0, z0}, up}, b{{x0 + size, 0.0, z0}, up};
            const SurfacePoint c{{x0 + size, 0.0, z0 + size}, up}, d{{x0, 0.0, z0 + size}, up};
            const std::uint32_t material = (i + j) % 2 ? kTileDark : kTileLight;
            out.triangle(a, b, c, material);
            out.triangle(a, c, d, material);
        }
    }
}

int scaled(double detail, int base) {
    return std::max(3, static_cast<int>(std::lround(base * std::sqrt(detail))));
}

// ---- Spec parsing ---------------------------------------------------------------------------

class DemoClip : public Sequence {
  public:
    explicit DemoClip(std::string spec, DemoClipParams params)
        : spec_(std::move(spec)), params_(params) {}
    FrameScene evaluate(double time_s) const override { return demo_clip_scene(params_, time_s); }
    double duration_s() const override { return params_.duration; }
    std::string description() const override {
        char buf[64];
        std::snprintf(buf, sizeof buf, " (procedural clip, %g s loop)", params_.duration);
        return spec_ + buf;
    }

  private:
    std::string spec_;
    DemoClipParams params_;
};

std::string clip_name(const std::string& spec) {
    const std::string rest = spec.substr(sizeof(kPrefix) - 1);
    return rest.substr(0, rest.find(':'));
}

std::string key_list(const BuiltinClipInfo& clip) {
    std::string s;
    for (const BuiltinKey& k : clip.keys) s += (s.empty() ? "" : ", ") + k.name;
    return s;
}

// Values of every key of `clip` in catalogue order, defaults filled in.
std::vector<double> parse_clip_values(const std::string& spec, const BuiltinClipInfo& clip) {
    std::vector<double> values;
    for (const BuiltinKey& k : clip.keys) values.push_back(k.default_value);
    std::vector<bool> seen(clip.keys.size(), false);
    const std::string head = std::string(kPrefix) + clip.name;
    if (spec.size() == head.size()) return values;
    std::string rest = spec.substr(head.size() + 1);  // after "builtin:<name>:"
    const FileLoc loc{spec};
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string item = rest.substr(0, comma);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw Error(loc,
                        "expected key=value, got '" + item + "' (keys: " + key_list(clip) + ")");
        const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
        const auto it = std::find_if(clip.keys.begin(), clip.keys.end(),
                                     [&](const BuiltinKey& k) { return k.name == key; });
        if (it == clip.keys.end())
            throw Error(loc, "unknown key '" + key + "' (keys: " + key_list(clip) + ")");
        const std::size_t index = static_cast<std::size_t>(it - clip.keys.begin());
        if (seen[index]) throw Error(loc, "key '" + key + "' given twice");
        seen[index] = true;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool is_number = !text.empty() && end == text.c_str() + text.size();
        if (!is_number || !(value >= it->min_value && value <= it->max_value) ||
            (it->integer && value != std::floor(value))) {
            char range[96];
            std::snprintf(range, sizeof range, "%g..%g", it->min_value, it->max_value);
            throw Error(loc, "bad value '" + text + "' for key '" + key + "' (expected " +
                                 (it->integer ? "an integer" : "a number") + " in " + range + ")");
        }
        values[index] = value;
        if (comma == std::string::npos) break;
        rest = rest.substr(comma + 1);
    }
    return values;
}

}  // namespace

FrameScene demo_clip_scene(const DemoClipParams& params, double time_s) {
    const double phase =
        2.0 * std::numbers::pi * time_s / params.duration;  // one loop per duration
    const double d = params.detail;
    FrameScene scene;
    scene.materials = demo_materials();
    MeshWriter out(scene);

    ground(out, scaled(d, 20), 10.0);
    column(out, phase, scaled(d, 96), scaled(d, 96));
    // The mirror sphere and the glass torus share one orbit, half a turn apart; each bobs.
    const double orbit = 3.1;
    const glm::dvec3 mirror_centre{orbit * std::cos(phase), 0.95 + 0.25 * std::sin(2.0 * phase),
                                   orbit * std::sin(phase)};
    sphere(out, mirror_centre, 0.75, scaled(d, 64), scaled(d, 32), kMirror);
    const glm::dvec3 glass_centre{-orbit * std::cos(phase), 1.15 - 0.2 * std::sin(2.0 * phase),
                                  -orbit * std::sin(phase)};
    torus(out, glass_centre, 0.7, 0.3, 1.1, 2.0 * phase, scaled(d, 72), scaled(d, 30), kGlass);
    // The lamp circles the other way, further out, starting behind the column.
    const double lamp_angle = -phase - 2.2;
    const glm::dvec3 lamp_centre{4.4 * std::cos(lamp_angle), 0.35, 4.4 * std::sin(lamp_angle)};
    sphere(out, lamp_centre, 0.3, scaled(d, 24), scaled(d, 12), kEmissive);

    Light spot;
    spot.type = LightType::spot;
    spot.position = {4.0f, 8.0f, 5.0f};
    spot.direction = glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) - spot.position);
    spot.color = {1.0f, 0.95f, 0.85f};
    spot.intensity = 220.0f;  // candela: ~2.4 lux at the column, 9.5 units away
    spot.inner_cone = static_cast<float>(25.0 * std::numbers::pi / 180.0);
    spot.outer_cone = static_cast<float>(38.0 * std::numbers::pi / 180.0);
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(glm::vec3(0.55f, -0.75f, 0.35f));
    sun.color = {0.8f, 0.88f, 1.0f};
    sun.intensity = 1.3f;  // lux
    scene.lights = {spot, sun};

    Camera camera;
    const double azimuth = 0.35 * std::sin(phase);
    camera.position = glm::vec3(rotate_y({0.0, 3.3, 9.6}, azimuth));
    camera.look_at = {0.0f, 1.1f, 0.0f};
    camera.up = {0.0f, 1.0f, 0.0f};
    camera.fov_y = 40.0f;
    scene.camera = camera;
    return scene;
}

const std::vector<BuiltinClipInfo>& builtin_clips() {
    static const std::vector<BuiltinClipInfo> clips = [] {
        std::vector<BuiltinClipInfo> v = {
            {"demo",
             "checkered ground, twisting column, orbiting mirror sphere and glass torus, a lamp, "
             "spot + sun shadows (~28K triangles at detail 1)",
             {{"detail", 1.0, 0.05, 64.0, false, "tessellation factor (triangles ~ 28K x detail)"},
              {"duration", 2.0, 0.01, 86400.0, false, "seconds of one seamless loop"}}},
        };
        for (BuiltinClipInfo& clip : hard_case_clip_infos()) v.push_back(std::move(clip));
        return v;
    }();
    return clips;
}

bool is_builtin_clip_spec(const std::string& spec) {
    if (spec.rfind(kPrefix, 0) != 0) return false;
    const std::string name = clip_name(spec);
    return std::any_of(builtin_clips().begin(), builtin_clips().end(),
                       [&](const BuiltinClipInfo& c) { return c.name == name; });
}

std::unique_ptr<Sequence> open_builtin_clip(const std::string& spec) {
    const std::string name = clip_name(spec);
    for (const BuiltinClipInfo& clip : builtin_clips()) {
        if (clip.name != name) continue;
        const std::vector<double> values = parse_clip_values(spec, clip);
        if (clip.name != "demo") return open_hard_case_clip(spec, clip, values);
        return std::make_unique<DemoClip>(spec, DemoClipParams{values[0], values[1]});
    }
    std::string names;
    for (const BuiltinClipInfo& c : builtin_clips()) names += (names.empty() ? "" : ", ") + c.name;
    throw Error(FileLoc{spec}, "unknown builtin clip '" + name + "' (clips: " + names + ")");
}

std::string builtin_clips_help() {
    std::string s;
    for (const BuiltinClipInfo& clip : builtin_clips()) {
        std::string line = clip.name;
        char sep = ':';
        for (const BuiltinKey& k : clip.keys) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%c%s=%g", sep, k.name.c_str(), k.default_value);
            line += buf;
            sep = ',';
        }
        s += line + "  " + clip.help + "\n";
    }
    return s;
}

}  // namespace reel
