#include "sequences/sequence.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <utility>

#include "kernels/host/error.h"
#include "sequences/builtin_meshes.h"
#include "sequences/gltf_sequence.h"
#include "sequences/mesh_input.h"
#include "sequences/obj_sequence.h"
#include "sequences/procedural_clips.h"

namespace reel {
namespace {

constexpr char kBuiltinPrefix[] = "builtin:";

// Builtin meshes that move (wave, explode) have no length of their own; this one gives
// `reel render builtin:wave` an animation by default (48 frames at 24 fps).
constexpr double kAnimatedMeshDuration = 2.0;

glm::vec3 to_vec3(const f32x4& v) { return {v.x, v.y, v.z}; }

// A mesh input rendered as a one-material scene. Static inputs are loaded once; builtin meshes
// that depend on time are regenerated per frame (they are procedural, so that is cheap).
class MeshSequence : public Sequence {
  public:
    MeshSequence(std::string spec, bool animated) : spec_(std::move(spec)), animated_(animated) {
        first_ = load_triangles(spec_, 0.0);
        camera_ = framing_camera(first_);
    }

    FrameScene evaluate(double time_s) const override {
        // Framed once on the first frame, so the camera does not follow the animation.
        return mesh_frame_scene(animated_ ? load_triangles(spec_, time_s) : first_, camera_);
    }

    double duration_s() const override { return animated_ ? kAnimatedMeshDuration : 0.0; }

    std::string description() const override {
        return spec_ + " (" + (animated_ ? "animated" : "static") + " mesh, " +
               std::to_string(first_.size()) + " triangles)";
    }

  private:
    std::string spec_;
    bool animated_;
    std::vector<Triangle> first_;
    Camera camera_;
};

bool is_animated_builtin_mesh(const std::string& spec) {
    const BuiltinSpec parsed = parse_builtin_spec(spec);  // throws for unknown names and keys
    for (const BuiltinMeshInfo& info : builtin_meshes())
        if (info.name == parsed.name) return info.animated;
    return false;
}

std::string lower_extension(const std::string& spec) {
    if (spec.rfind(kBuiltinPrefix, 0) == 0) return "";
    const auto dot = spec.rfind('.');
    if (dot == std::string::npos) return "";
    std::string ext = spec.substr(dot);
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

bool is_gltf_path(const std::string& spec) {
    const std::string ext = lower_extension(spec);
    return ext == ".gltf" || ext == ".glb";
}

// An .obj spec with a '%' or '#' in its file name, unless a file of exactly that name exists
// ("scan#2.obj" stays a single file).
bool is_obj_pattern(const std::string& spec) {
    if (lower_extension(spec) != ".obj" || !FramePattern::looks_like_pattern(spec)) return false;
    std::error_code ec;
    return !std::filesystem::is_regular_file(spec, ec);
}

}  // namespace

Sequence::~Sequence() = default;

std::string Sequence::description() const {
    const double d = duration_s();
    return d > 0 ? "animated scene, " + std::to_string(d) + " s" : "static scene";
}

FrameScene Sequence::evaluate_posed(double, RigPose&) const {
    throw InternalError("evaluate_posed() called on a sequence without a rig: " + description());
}

void print_scene_warnings(const std::vector<std::string>& warnings, std::FILE* out) {
    if (!out) return;
    std::set<std::string> printed;
    for (const std::string& w : warnings)
        if (printed.insert(w).second) std::fprintf(out, "warning: %s\n", w.c_str());
    std::fflush(out);
}

std::unique_ptr<Sequence> open_sequence_warning_on_stderr(const std::string& spec,
                                                          const SequenceOptions& options) {
    std::vector<std::string> warnings;
    std::unique_ptr<Sequence> sequence = open_sequence(spec, options, &warnings);
    print_scene_warnings(warnings, stderr);
    return sequence;
}

std::unique_ptr<Sequence> open_sequence(const std::string& spec, const SequenceOptions& options,
                                        std::vector<std::string>* warnings) {
    if (is_gltf_path(spec)) {
        GltfSceneOptions gltf;
        gltf.animation = options.animation;
        gltf.scene = options.scene;
        gltf.camera = options.camera;
        gltf.broken_textures = options.broken_textures;
        return open_gltf_sequence(spec, gltf, warnings);
    }
    // Only glTF scenes have animations, scenes to choose from or more than one camera.
    if (!options.animation.empty())
        throw Error(FileLoc{spec}, "has no animation '" + options.animation +
                                       "' (animations are read from glTF scenes only)");
    if (!options.scene.empty())
        throw Error(FileLoc{spec}, "has no glTF scene '" + options.scene +
                                       "' (scenes are chosen in glTF files only)");
    if (options.camera > 0)
        throw Error(FileLoc{spec}, "has no camera " + std::to_string(options.camera) +
                                       " (only its own camera, 0)");
    if (spec.rfind(kBuiltinPrefix, 0) == 0) {
        if (is_builtin_clip_spec(spec)) return open_builtin_clip(spec);
        return std::make_unique<MeshSequence>(spec, is_animated_builtin_mesh(spec));
    }
    if (is_obj_pattern(spec)) {
        ObjSequenceOptions obj;
        obj.fps = options.fps;
        obj.missing = options.missing;
        return std::make_unique<ObjSequence>(spec, obj, warnings);
    }
    if (lower_extension(spec) == ".obj") return open_obj_file(spec, warnings);
    return std::make_unique<MeshSequence>(spec, false);
}

Camera framing_camera(std::span<const Triangle> triangles, float fov_y) {
    Camera camera;
    camera.fov_y = fov_y;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Triangle& t : triangles) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            lo = glm::min(lo, to_vec3(v));
            hi = glm::max(hi, to_vec3(v));
        }
    }
    const glm::vec3 extent = hi - lo;
    const float radius = 0.5f * glm::length(extent);
    if (triangles.empty() || !std::isfinite(radius) || !(radius > 0.0f)) return camera;

    const glm::vec3 centre = 0.5f * (lo + hi);
    // Look at the centre from front-right-above, from the nearest distance at which every
    // corner of the bounds lies inside the vertical fov and a 16:9 horizontal one, plus 10%.
    // (The bounding sphere would leave a flat object small in the frame.)
    const glm::vec3 view_dir = glm::normalize(glm::vec3(0.55f, 0.45f, 1.0f));  // to the camera
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), view_dir));
    const glm::vec3 up = glm::cross(view_dir, right);
    const float tan_y = std::tan(0.5f * fov_y * 3.14159265f / 180.0f);
    const float tan_x = tan_y * 16.0f / 9.0f;
    float distance = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y,
                          corner & 4 ? hi.z : lo.z);
        const glm::vec3 d = p - centre;
        const float towards = glm::dot(d, view_dir);  // corner depth towards the camera
        distance = std::max({distance, towards + std::abs(glm::dot(d, up)) / tan_y,
                             towards + std::abs(glm::dot(d, right)) / tan_x});
    }
    // Never inside the bounds: the near side must stay in front of the camera.
    distance = std::max(1.1f * distance, 1.05f * radius);
    camera.position = centre + distance * view_dir;
    camera.look_at = centre;
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    return camera;
}

FrameScene mesh_frame_scene(std::vector<Triangle> triangles, const Camera& camera) {
    FrameScene scene;
    scene.triangles = std::move(triangles);
    scene.material_ids.assign(scene.triangles.size(), 0);
    Material grey;
    grey.name = "default";
    grey.base_color = glm::vec3(0.7f);
    scene.materials.push_back(grey);
    scene.lights.push_back(default_light());
    scene.camera = camera;
    return scene;
}

Light default_light() {
    Light light;
    light.type = LightType::directional;
    light.direction = glm::normalize(glm::vec3(-0.45f, -1.0f, -0.6f));
    light.color = glm::vec3(1.0f);
    // About 0.75 of white for an albedo-0.7 surface facing the light, under the 1/pi Lambert
    // convention of glTF's KHR_lights_punctual (illuminance in lux).
    light.intensity = 3.4f;
    return light;
}

}  // namespace reel
