// job_to_yaml(): the resolved job written back as a job file (reel render --dry-run).

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "renderer/job/job.h"

namespace reel {
namespace {

// Floats as the shortest decimal that reads back to the same float ("0.05", not 0.0500000007).
double clean(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", v);
    return std::strtod(buf, nullptr);
}

void emit_vec3(YAML::Emitter& out, const glm::vec3& v) {
    out << YAML::Flow << YAML::BeginSeq << clean(v.x) << clean(v.y) << clean(v.z) << YAML::EndSeq;
}

}  // namespace

std::string job_to_yaml(const Job& job) {
    YAML::Emitter out;
    out.SetDoublePrecision(15);
    out << YAML::BeginMap;
    out << YAML::Key << "scene" << YAML::Value << job.scene;
    out << YAML::Key << "animation" << YAML::Value;
    if (job.animation_name.empty())
        out << job.animation_index;
    else
        out << job.animation_name;
    // Only when set: the default scene has no value of its own to write (like frames.end).
    if (job.gltf_scene_index)
        out << YAML::Key << "gltf_scene" << YAML::Value << *job.gltf_scene_index;
    else if (!job.gltf_scene_name.empty())
        out << YAML::Key << "gltf_scene" << YAML::Value << job.gltf_scene_name;
    out << YAML::Key << "frames" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "start" << YAML::Value << job.frames.start;
    if (job.frames.end) out << YAML::Key << "end" << YAML::Value << *job.frames.end;
    out << YAML::Key << "step" << YAML::Value << job.frames.step;
    out << YAML::Key << "missing" << YAML::Value
        << (job.missing_frames == MissingFrames::hold ? "hold" : "error") << YAML::EndMap;
    out << YAML::Key << "fps" << YAML::Value << job.fps;
    out << YAML::Key << "textures" << YAML::Value
        << (job.broken_textures == BrokenTextures::skip ? "skip-broken" : "error");

    out << YAML::Key << "camera" << YAML::Value;
    if (!job.camera.gltf && !job.camera.pose) out << YAML::Flow;
    out << YAML::BeginMap;
    if (job.camera.gltf) out << YAML::Key << "gltf" << YAML::Value << *job.camera.gltf;
    if (const auto& c = job.camera.pose) {
        out << YAML::Key << "position" << YAML::Value;
        emit_vec3(out, c->position);
        out << YAML::Key << "look_at" << YAML::Value;
        emit_vec3(out, c->look_at);
        out << YAML::Key << "up" << YAML::Value;
        emit_vec3(out, c->up);
        out << YAML::Key << "fov_y" << YAML::Value << clean(c->fov_y);
    }
    out << YAML::EndMap;

    const RenderSettings& s = job.render;
    out << YAML::Key << "image" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "width" << YAML::Value << s.width;
    out << YAML::Key << "height" << YAML::Value << s.height;
    out << YAML::Key << "spp" << YAML::Value << s.spp << YAML::EndMap;
    out << YAML::Key << "render" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "max_depth" << YAML::Value << s.max_depth;
    out << YAML::Key << "background" << YAML::Value;
    emit_vec3(out, s.background);
    out << YAML::Key << "ambient" << YAML::Value << clean(s.ambient) << YAML::EndMap;

    out << YAML::Key << "lights" << YAML::Value;
    if (job.lights.empty()) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const Light& l : job.lights) {
        const char* type = l.type == LightType::spot          ? "spot"
                           : l.type == LightType::directional ? "directional"
                                                              : "point";
        out << YAML::BeginMap << YAML::Key << "type" << YAML::Value << type;
        if (l.type != LightType::directional) {
            out << YAML::Key << "position" << YAML::Value;
            emit_vec3(out, l.position);
        }
        if (l.type != LightType::point) {
            out << YAML::Key << "direction" << YAML::Value;
            emit_vec3(out, l.direction);
        }
        out << YAML::Key << "color" << YAML::Value;
        emit_vec3(out, l.color);
        out << YAML::Key << "intensity" << YAML::Value << clean(l.intensity);
        if (l.type == LightType::spot) {
            out << YAML::Key << "inner_cone" << YAML::Value
                << clean(l.inner_cone * 180.0 / std::numbers::pi);
            out << YAML::Key << "outer_cone" << YAML::Value
                << clean(l.outer_cone * 180.0 / std::numbers::pi);
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq;

    const BuildSettings& b = job.bvh;
    out << YAML::Key << "bvh" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "builder" << YAML::Value << job.builder;
    out << YAML::Key << "bins" << YAML::Value << b.bins;
    out << YAML::Key << "top_bins" << YAML::Value << b.top_bins;
    out << YAML::Key << "top_bins_threshold" << YAML::Value << b.top_bins_threshold;
    out << YAML::Key << "leaf_size" << YAML::Value << b.leaf_size;
    out << YAML::Key << "max_leaf_size" << YAML::Value << b.max_leaf_size;
    out << YAML::Key << "k_traversal" << YAML::Value << clean(b.k_traversal);
    out << YAML::Key << "k_intersect" << YAML::Value << clean(b.k_intersect);
    out << YAML::Key << "large_threshold" << YAML::Value << b.large_threshold;
    out << YAML::Key << "small_threshold" << YAML::Value << b.small_threshold;
    out << YAML::Key << "max_depth" << YAML::Value << b.max_depth << YAML::EndMap;
    out << YAML::Key << "device" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << to_string(job.device.type);
    if (!job.device.platform.empty())
        out << YAML::Key << "platform" << YAML::Value << job.device.platform;
    out << YAML::EndMap;

    out << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "dir" << YAML::Value << job.output.dir;
    out << YAML::Key << "pattern" << YAML::Value << job.output.pattern;
    out << YAML::Key << "stats" << YAML::Value << job.output.stats;
    out << YAML::Key << "half" << YAML::Value << job.output.half;
    out << YAML::Key << "preview" << YAML::Value << job.output.preview;
    out << YAML::Key << "movie" << YAML::Value;
    if (const auto& m = job.output.movie) {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "mp4" << YAML::Value << m->mp4;
        out << YAML::Key << "gif" << YAML::Value << m->gif;
        out << YAML::Key << "contact_sheet" << YAML::Value << m->contact_sheet;
        out << YAML::Key << "every" << YAML::Value << m->every << YAML::EndMap;
    } else {
        out << false;
    }
    out << YAML::EndMap;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

}  // namespace reel
