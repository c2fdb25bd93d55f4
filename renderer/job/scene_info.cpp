#include "renderer/job/scene_info.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "kernels/host/error.h"
#include "renderer/job/job.h"
#include "renderer/util/format.h"
#include "sequences/gltf_sequence.h"
#include "sequences/obj_sequence.h"
#include "sequences/procedural_clips.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

bool is_job_file(const std::string& input) {
    if (input.rfind("builtin:", 0) == 0) return false;
    std::string ext = fs::path(input).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".yaml" || ext == ".yml";
}

std::string kind_of(const Sequence& sequence, const std::string& spec) {
    if (dynamic_cast<const GltfSequence*>(&sequence)) return "gltf";
    if (dynamic_cast<const ObjSequence*>(&sequence)) return "obj-sequence";
    if (spec.rfind("builtin:", 0) == 0)
        return is_builtin_clip_spec(spec) ? "builtin-clip" : "builtin-mesh";
    std::string ext = fs::path(spec).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj" ? "obj" : "mesh";
}

// At most `limit` frames of `frames`, evenly spread, always with the first and the last.
std::vector<int> sample(const std::vector<int>& frames, int limit) {
    if (frames.size() <= static_cast<std::size_t>(limit) || limit < 2) return frames;
    std::vector<int> out;
    const double step = static_cast<double>(frames.size() - 1) / (limit - 1);
    for (int i = 0; i < limit; ++i)
        out.push_back(frames[static_cast<std::size_t>(std::llround(i * step))]);
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void add_features(TraceFeatures& into, const TraceFeatures& f) {
    for (const TraceFeatureSwitch& s : kTraceFeatureSwitches) into.*s.flag |= f.*s.flag;
}

std::vector<std::string> feature_names(const TraceFeatures& f) {
    std::vector<std::string> names;
    for (const TraceFeatureSwitch& s : kTraceFeatureSwitches)
        if (f.*s.flag) names.push_back(s.name);
    return names;
}

const char* light_type(LightType t) {
    return t == LightType::point ? "point" : t == LightType::spot ? "spot" : "directional";
}

nlohmann::ordered_json vec3(const glm::vec3& v) { return {v.x, v.y, v.z}; }

std::string vec3_text(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x, v.y, v.z);
    return buf;
}

}  // namespace

SceneInfo scene_info(const std::string& input, const SceneInfoOptions& options) {
    SceneInfo info;
    info.input = input;
    Job job;
    if (is_job_file(input)) {
        job = load_job(input);
        info.job = job.path;
    } else {
        job.scene = input;
        job.scene_loc = FileLoc{input};
    }
    if (options.fps) {
        if (!(*options.fps > 0.0)) throw Error(FileLoc{"--fps"}, "must be positive");
        job.fps = *options.fps;
    }
    info.scene = job.scene;
    info.fps = job.fps;
    info.max_depth = job.render.max_depth;

    const SequenceOptions sequence_opts = sequence_options(job);
    std::unique_ptr<Sequence> sequence;
    try {
        sequence = open_sequence(job.scene, sequence_opts, &info.warnings);
    } catch (const InternalError&) {
        throw;
    } catch (const Error& e) {
        if (info.job.empty()) throw;
        throw Error(job.scene_loc, e.what());
    }
    info.kind = kind_of(*sequence, job.scene);
    info.description = sequence->description();
    info.duration_s = sequence->duration_s();

    const auto* obj = dynamic_cast<const ObjSequence*>(sequence.get());
    if (obj) {
        const std::vector<long long>& files = obj->file_indices();
        info.obj_files = std::make_pair(files.front(), files.back());
        info.obj_missing =
            (files.back() - files.front() + 1) - static_cast<long long>(files.size());
        // A bare pattern starts at its first file; a job says where it starts.
        if (info.job.empty())
            job.frames.start = static_cast<int>(std::min<long long>(files.front(), 9'999'999));
    }
    info.frames = job_frame_list(job, info.duration_s);
    info.sampled_frames = sample(info.frames, std::max(1, options.max_samples));

    bool first = true;
    for (const int f : info.sampled_frames) {
        FrameScene scene = sequence->evaluate(f / job.fps);
        scene.lights.insert(scene.lights.end(), job.lights.begin(), job.lights.end());
        const std::size_t n = scene.triangles.size();
        if (first || n < info.triangles_min) {
            info.triangles_min = n;
            info.triangles_min_frame = f;
        }
        if (first || n > info.triangles_max) {
            info.triangles_max = n;
            info.triangles_max_frame = f;
        }
        add_features(info.features, scene_features(scene));
        if (first) {
            for (std::size_t i = 0; i < scene.lights.size(); ++i)
                info.lights.push_back({scene.lights[i], i + job.lights.size() < scene.lights.size()
                                                            ? "scene"
                                                            : "job"});
            info.materials = scene.materials;
            info.textures = static_cast<int>(scene.textures.size());
            if (job.camera.pose) info.cameras.push_back({"job camera", true, true});
            if (const auto* gltf = dynamic_cast<const GltfSequence*>(sequence.get())) {
                // The glTF camera frame 0 uses is the chosen one, else the first perspective one.
                int used = sequence_opts.camera;
                for (const GltfCameraInstance& c : gltf->scene().cameras())
                    if (used < 0 && c.perspective) used = c.camera;
                for (const GltfCameraInstance& c : gltf->scene().cameras())
                    info.cameras.push_back({"glTF camera " + std::to_string(c.camera) + " (node " +
                                                std::to_string(c.node) + ")",
                                            !job.camera.pose && c.camera == used, c.perspective});
                if (used < 0 && !job.camera.pose)
                    info.cameras.push_back(
                        {"framing (the file has no perspective camera)", true, true});
            } else if (!job.camera.pose) {
                info.cameras.push_back({scene.camera ? "the scene's own" : "framing", true, true});
            }
        }
        first = false;
    }
    info.defines = trace_defines(info.features, info.max_depth);

    if (const auto* gltf = dynamic_cast<const GltfSequence*>(sequence.get())) {
        const std::vector<std::string> names = gltf_scene_names(gltf->scene().document());
        const int shown = gltf->scene().geometry().tree().scene();
        for (std::size_t i = 0; i < names.size(); ++i)
            info.scenes.push_back({static_cast<int>(i), names[i], static_cast<int>(i) == shown});
        const GltfAnimation* chosen = gltf->scene().animation();
        for (const GltfAnimationInfo& a : gltf_animations(gltf->scene().document())) {
            SceneInfoAnimation out;
            out.index = a.index;
            out.name = a.name;
            out.duration_s = a.duration_s;
            out.chosen = chosen && chosen->index() == a.index;
            for (const GltfChannelInfo& c : a.channels)
                out.channels.push_back({c.node, to_string(c.path), to_string(c.interpolation)});
            info.animations.push_back(std::move(out));
        }
    }
    return info;
}

std::string scene_info_json(const SceneInfo& info) {
    nlohmann::ordered_json j;
    j["input"] = info.input;
    if (!info.job.empty()) j["job"] = info.job;
    j["scene"] = info.scene;
    j["kind"] = info.kind;
    j["description"] = info.description;
    j["fps"] = info.fps;
    j["duration_s"] = info.duration_s;
    j["frame_count"] = info.frames.size();
    j["first_frame"] = info.frames.empty() ? 0 : info.frames.front();
    j["last_frame"] = info.frames.empty() ? 0 : info.frames.back();
    j["sampled_frames"] = info.sampled_frames.size();
    j["triangles"] = {{"min", info.triangles_min},
                      {"min_frame", info.triangles_min_frame},
                      {"max", info.triangles_max},
                      {"max_frame", info.triangles_max_frame}};
    if (info.obj_files)
        j["obj_files"] = {{"first", info.obj_files->first},
                          {"last", info.obj_files->second},
                          {"missing", info.obj_missing}};
    j["scenes"] = nlohmann::ordered_json::array();
    for (const SceneInfoScene& sc : info.scenes)
        j["scenes"].push_back({{"index", sc.index}, {"name", sc.name}, {"chosen", sc.chosen}});
    nlohmann::ordered_json animations = nlohmann::ordered_json::array();
    for (const SceneInfoAnimation& a : info.animations) {
        nlohmann::ordered_json ja;
        ja["index"] = a.index;
        ja["name"] = a.name;
        ja["duration_s"] = a.duration_s;
        ja["chosen"] = a.chosen;
        ja["channels"] = nlohmann::ordered_json::array();
        for (const SceneInfoAnimation::Channel& c : a.channels)
            ja["channels"].push_back(
                {{"node", c.node}, {"path", c.path}, {"interpolation", c.interpolation}});
        animations.push_back(ja);
    }
    j["animations"] = animations;
    j["cameras"] = nlohmann::ordered_json::array();
    for (const SceneInfoCamera& c : info.cameras)
        j["cameras"].push_back(
            {{"source", c.source}, {"used", c.used}, {"perspective", c.perspective}});
    j["lights"] = nlohmann::ordered_json::array();
    for (const SceneInfoLight& l : info.lights) {
        nlohmann::ordered_json jl;
        jl["type"] = light_type(l.light.type);
        jl["source"] = l.source;
        if (l.light.type != LightType::directional) jl["position"] = vec3(l.light.position);
        if (l.light.type != LightType::point) jl["direction"] = vec3(l.light.direction);
        jl["color"] = vec3(l.light.color);
        jl["intensity"] = l.light.intensity;
        j["lights"].push_back(jl);
    }
    j["materials"] = nlohmann::ordered_json::array();
    for (const Material& m : info.materials) {
        nlohmann::ordered_json jm;
        jm["name"] = m.name;
        jm["base_color"] = vec3(m.base_color);
        jm["texture"] = m.base_color_texture >= 0;
        jm["specular"] = m.specular;
        jm["shininess"] = m.shininess;
        jm["mirror"] = m.mirror;
        jm["transmission"] = m.transmission;
        jm["ior"] = m.ior;
        jm["emission"] = vec3(m.emission);
        j["materials"].push_back(jm);
    }
    j["textures"] = info.textures;
    j["features"] = feature_names(info.features);
    j["max_depth"] = info.max_depth;
    j["defines"] = info.defines;
    j["warnings"] = info.warnings;
    return j.dump(2) + "\n";
}

std::string scene_info_text(const SceneInfo& info) {
    std::string s;
    auto line = [&](const std::string& key, const std::string& value) {
        std::string k = key;
        if (k.size() < 12) k.resize(12, ' ');
        s += k + " " + value + "\n";
    };
    if (!info.job.empty()) line("job", info.job);
    line("scene", info.description);
    line("kind", info.kind);
    std::string frames = std::to_string(info.frames.size()) + " at " + format("%g", info.fps) +
                         " fps, duration " + format("%.4g", info.duration_s) + " s";
    if (!info.frames.empty())
        frames += " (frames " + std::to_string(info.frames.front()) + ".." +
                  std::to_string(info.frames.back()) + ")";
    line("frames", frames);
    if (info.obj_files)
        line("files", std::to_string(info.obj_files->first) + ".." +
                          std::to_string(info.obj_files->second) + ", " +
                          std::to_string(info.obj_missing) + " missing between");
    std::string tris = info.triangles_min == info.triangles_max
                           ? std::to_string(info.triangles_min) + " per frame"
                           : std::to_string(info.triangles_min) + " (frame " +
                                 std::to_string(info.triangles_min_frame) + ") .. " +
                                 std::to_string(info.triangles_max) + " (frame " +
                                 std::to_string(info.triangles_max_frame) + ")";
    if (info.sampled_frames.size() < info.frames.size())
        tris += ", sampled at " + std::to_string(info.sampled_frames.size()) + " of " +
                std::to_string(info.frames.size()) + " frames";
    line("triangles", tris);
    if (!info.scenes.empty()) {
        line("scenes", std::to_string(info.scenes.size()));
        for (const SceneInfoScene& sc : info.scenes)
            s += "  " + std::string(sc.chosen ? "* " : "  ") + std::to_string(sc.index) +
                 (sc.name.empty() ? "" : " '" + sc.name + "'") + "\n";
    }
    if (!info.animations.empty()) {
        line("animations", std::to_string(info.animations.size()));
        for (const SceneInfoAnimation& a : info.animations) {
            std::vector<std::string> kinds;
            for (const SceneInfoAnimation::Channel& c : a.channels) {
                const std::string k = c.path + " " + c.interpolation;
                if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
            }
            std::string channels;
            for (const std::string& k : kinds) channels += (channels.empty() ? "" : ", ") + k;
            s += "  " + std::string(a.chosen ? "* " : "  ") + std::to_string(a.index) +
                 (a.name.empty() ? "" : " '" + a.name + "'") + "  " + format("%.4g", a.duration_s) +
                 " s, " + std::to_string(a.channels.size()) +
                 (a.channels.size() == 1 ? " channel: " : " channels: ") + channels + "\n";
        }
    }
    line("cameras", std::to_string(info.cameras.size()));
    for (const SceneInfoCamera& c : info.cameras)
        s += "  " + std::string(c.used ? "* " : "  ") + c.source +
             (c.perspective ? "" : " (orthographic, unused)") + "\n";
    line("lights", std::to_string(info.lights.size()));
    for (const SceneInfoLight& l : info.lights) {
        std::string where;
        if (l.light.type != LightType::directional) where += " at " + vec3_text(l.light.position);
        if (l.light.type != LightType::point) where += " towards " + vec3_text(l.light.direction);
        s += "    " + std::string(light_type(l.light.type)) + where + ", intensity " +
             format("%g", l.light.intensity) + " (" + l.source + ")\n";
    }
    line("materials",
         std::to_string(info.materials.size()) +
             (info.textures > 0 ? ", " + std::to_string(info.textures) + " textures" : ""));
    for (const Material& m : info.materials) {
        std::string traits;
        auto add = [&](const std::string& t) { traits += ", " + t; };
        if (m.base_color_texture >= 0) add("textured");
        if (m.specular > 0)
            add("specular " + format("%g", m.specular) + " shininess " + format("%g", m.shininess));
        if (m.mirror > 0) add("mirror " + format("%g", m.mirror));
        if (m.transmission > 0)
            add("glass " + format("%g", m.transmission) + " ior " + format("%g", m.ior));
        if (m.emission != glm::vec3(0.0f)) add("emission " + vec3_text(m.emission));
        s += "    " + (m.name.empty() ? std::string("(unnamed)") : m.name) + ": base " +
             vec3_text(m.base_color) + traits + "\n";
    }
    std::string features;
    for (const std::string& f : feature_names(info.features))
        features += (features.empty() ? "" : ", ") + f;
    line("features", features.empty() ? "(none: Lambert only)" : features);
    line("defines", info.defines.empty() ? "(none)" : info.defines);
    for (const std::string& w : info.warnings) line("warning", w);
    return s;
}

}  // namespace reel
