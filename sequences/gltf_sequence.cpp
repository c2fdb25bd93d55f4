#include "sequences/gltf_sequence.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "sequences/gltf_rig.h"

namespace reel {

GltfSequence::GltfSequence(GltfScene scene) : scene_(std::move(scene)) {
    const FrameScene first = scene_.evaluate(0.0);
    if (!first.camera) fallback_camera_ = framing_camera(first.triangles);
}

const Rig* GltfSequence::rig() const {
    std::call_once(rig_once_, [this] { rig_.emplace(make_gltf_rig(scene_.geometry())); });
    return &*rig_;
}

FrameScene GltfSequence::evaluate(double time_s) const {
    FrameScene frame = scene_.evaluate(time_s);
    if (frame.lights.empty()) frame.lights.push_back(default_light());
    if (!frame.camera) frame.camera = fallback_camera_;
    return frame;
}

FrameScene GltfSequence::evaluate_posed(double time_s, RigPose& pose) const {
    FrameScene frame = scene_.evaluate_posed(time_s, pose);
    if (frame.lights.empty()) frame.lights.push_back(default_light());
    if (!frame.camera) frame.camera = fallback_camera_;
    return frame;
}

std::string GltfSequence::description() const {
    std::string s = std::filesystem::path(scene_.path()).filename().string() + " (glTF, ";
    // Which scene is shown matters only when there is a choice (the job's gltf_scene).
    const std::vector<std::string> scenes = gltf_scene_names(scene_.document());
    if (const int shown = scene_.geometry().tree().scene(); scenes.size() > 1 && shown >= 0) {
        const std::string& name = scenes[static_cast<std::size_t>(shown)];
        s += "scene " + std::to_string(shown) + (name.empty() ? "" : " '" + name + "'") + ", ";
    }
    if (const GltfAnimation* a = scene_.animation()) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.3g s", a->duration_s());
        s += "animation " + std::to_string(a->index()) +
             (a->name().empty() ? "" : " '" + a->name() + "'") + ", " + seconds + ", ";
    } else {
        s += "static, ";
    }
    return s + std::to_string(scene_.triangle_count()) + " triangles)";
}

std::unique_ptr<Sequence> open_gltf_sequence(const std::string& path,
                                             const GltfSceneOptions& options,
                                             std::vector<std::string>* warnings) {
    return std::make_unique<GltfSequence>(GltfScene::open(path, options, warnings));
}

}  // namespace reel
