#include "sequences/hard_case_clips.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <limits>
#include <numbers>
#include <utility>

#include "kernels/host/error.h"
#include "sequences/builtin_meshes.h"

namespace reel {
namespace {

constexpr char kClipPrefix[] = "hard-";
constexpr const char* kCases[] = {"one-point", "identical", "coplanar",    "slivers",
                                  "far",       "tiny",      "mixed-scale", "degenerate-mix"};

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::max()};
    glm::dvec3 hi{-std::numeric_limits<double>::max()};
};

Box bounds_of(const std::vector<Triangle>& triangles) {
    Box b;
    for (const Triangle& t : triangles)
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            const glm::dvec3 p(v.x, v.y, v.z);
            b.lo = glm::min(b.lo, p);
            b.hi = glm::max(b.hi, p);
        }
    return b;
}

f32x4 point(const glm::dvec3& p) {
    return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), 0.0f};
}

class HardCaseClip : public Sequence {
  public:
    HardCaseClip(std::string spec, std::vector<Triangle> triangles, bool ground, double duration)
        : spec_(std::move(spec)),
          triangles_(std::move(triangles)),
          ground_(ground),
          duration_(duration) {}
    FrameScene evaluate(double time_s) const override {
        return hard_case_scene(triangles_, ground_, time_s, duration_);
    }
    double duration_s() const override { return duration_; }
    std::string description() const override {
        char buf[96];
        std::snprintf(buf, sizeof buf, " (hard-case clip, %zu triangles, %g s orbit)",
                      triangles_.size(), duration_);
        return spec_ + buf;
    }

  private:
    std::string spec_;
    std::vector<Triangle> triangles_;
    bool ground_;
    double duration_;
};

}  // namespace

std::vector<BuiltinClipInfo> hard_case_clip_infos() {
    std::vector<BuiltinClipInfo> clips;
    for (const BuiltinMeshInfo& mesh : builtin_meshes()) {
        if (std::find_if(std::begin(kCases), std::end(kCases),
                         [&](const char* c) { return mesh.name == c; }) == std::end(kCases))
            continue;
        BuiltinClipInfo clip;
        clip.name = kClipPrefix + mesh.name;
        clip.help = "the hard case builtin:" + mesh.name + " (" + mesh.help +
                    ") lit, on a ground quad, with an orbiting camera";
        clip.keys = mesh.keys;
        clip.keys.push_back({"ground", 1, 0, 1, true, "1: a ground quad under the case"});
        clip.keys.push_back({"duration", 4.0, 0.01, 86400.0, false, "seconds of one orbit"});
        clips.push_back(std::move(clip));
    }
    return clips;
}

FrameScene hard_case_scene(const std::vector<Triangle>& triangles, bool ground, double time_s,
                           double duration_s) {
    FrameScene scene;
    scene.materials.resize(2);
    Material& subject = scene.materials[0];
    subject.name = "case";
    subject.base_color = {0.8f, 0.35f, 0.1f};
    subject.specular = 0.4f;
    subject.shininess = 48.0f;
    Material& floor = scene.materials[1];
    floor.name = "ground";
    floor.base_color = glm::vec3(0.6f);
    scene.triangles = triangles;
    scene.material_ids.assign(triangles.size(), 0);

    const Box box = bounds_of(triangles);
    const glm::dvec3 centre = triangles.empty() ? glm::dvec3(0.0) : 0.5 * (box.lo + box.hi);
    const glm::dvec3 extent = triangles.empty() ? glm::dvec3(0.0) : box.hi - box.lo;
    double size = std::max({extent.x, extent.y, extent.z});
    // Zero extent (one-point) or a box so small that float cannot place a camera beside it:
    // frame a box of side 1 instead. The float spacing at the centre bounds the second case.
    const double spacing = std::ldexp(glm::length(centre), -20);
    if (!(size > spacing) || !std::isfinite(size)) size = std::max(1.0, spacing * 16.0);
    const glm::dvec3 half(0.5 * size);
    // framing_camera() reads only the bounds: one triangle from corner to corner is enough.
    const Triangle frame_box{point(centre - half), point(centre + half), point(centre - half)};
    Camera camera = framing_camera(std::span<const Triangle>(&frame_box, 1));

    if (ground) {
        const double y = (triangles.empty() ? centre.y : box.lo.y) - 0.02 * size;
        const double r = 2.0 * size;
        const f32x4 a = point({centre.x - r, y, centre.z - r}),
                    b = point({centre.x + r, y, centre.z - r});
        const f32x4 c = point({centre.x + r, y, centre.z + r}),
                    d = point({centre.x - r, y, centre.z + r});
        // Counter-clockwise seen from above: the geometric normal points up.
        scene.triangles.push_back({a, d, c});
        scene.triangles.push_back({a, c, b});
        scene.material_ids.push_back(1);
        scene.material_ids.push_back(1);
    }

    // One orbit per duration about the vertical axis through the centre.
    const double angle = 2.0 * std::numbers::pi * time_s / duration_s;
    const glm::dvec3 offset = glm::dvec3(camera.position) - centre;
    const double c = std::cos(angle), s = std::sin(angle);
    camera.position = glm::vec3(
        centre + glm::dvec3(c * offset.x + s * offset.z, offset.y, -s * offset.x + c * offset.z));
    camera.look_at = glm::vec3(centre);
    scene.camera = camera;

    scene.lights.push_back(default_light());
    Light lamp;
    lamp.type = LightType::point;
    const double distance = glm::length(offset);
    lamp.position = glm::vec3(centre + distance * glm::normalize(glm::dvec3(-0.6, 0.8, 0.5)));
    // About 1.5 lux at the centre whatever the scale: candela grow with distance squared.
    lamp.intensity = static_cast<float>(1.5 * distance * distance);
    lamp.color = {1.0f, 0.95f, 0.9f};
    scene.lights.push_back(lamp);
    return scene;
}

std::unique_ptr<Sequence> open_hard_case_clip(const std::string& spec, const BuiltinClipInfo& clip,
                                              const std::vector<double>& values) {
    if (clip.name.rfind(kClipPrefix, 0) != 0 || values.size() != clip.keys.size())
        throw InternalError("internal error: not a hard-case clip: '" + clip.name + "'");
    // The mesh's own keys go back through the builtin mesh parser, so ranges match reel bvh.
    std::string mesh_spec = "builtin:" + clip.name.substr(sizeof(kClipPrefix) - 1);
    bool ground = true;
    double duration = 4.0;
    char sep = ':';
    for (std::size_t i = 0; i < clip.keys.size(); ++i) {
        const std::string& key = clip.keys[i].name;
        if (key == "ground") {
            ground = values[i] != 0.0;
        } else if (key == "duration") {
            duration = values[i];
        } else {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%c%s=%.17g", sep, key.c_str(), values[i]);
            mesh_spec += buf;
            sep = ',';
        }
    }
    std::vector<Triangle> triangles = builtin_triangles(parse_builtin_spec(mesh_spec), 0.0);
    return std::make_unique<HardCaseClip>(spec, std::move(triangles), ground, duration);
}

}  // namespace reel
