#include "sequences/gltf_scene.h"

#include <tiny_gltf.h>

#include "kernels/host/error.h"
#include "sequences/gltf_extensions.h"
#include "sequences/gltf_rig.h"

namespace reel {

GltfScene GltfScene::open(const std::string& path, const GltfSceneOptions& options,
                          std::vector<std::string>* warnings) {
    GltfScene s;
    s.doc_ = std::make_unique<GltfDocument>(GltfDocument::load(path, warnings));
    const GltfDocument& doc = *s.doc_;
    check_gltf_extensions(doc, warnings);
    s.geometry_ = GltfGeometry::prepare(
        doc, options.scene.empty() ? -1 : find_gltf_scene(doc, options.scene));
    if (s.geometry_.triangle_count() == 0) {
        throw Error(FileLoc{path},
                    "no triangles in scene " + std::to_string(s.geometry_.tree().scene()));
    }
    s.materials_ = read_gltf_materials(doc, warnings, options.broken_textures);

    const bool any = !doc.model().animations.empty();
    if (options.animate && (any || !options.animation.empty())) {
        const int index =
            options.animation.empty() ? 0 : find_gltf_animation(doc, options.animation);
        s.animation_ = GltfAnimation::prepare(doc, index, warnings);
    }

    s.cameras_ = gltf_camera_instances(doc, s.geometry_.tree());
    s.lights_ = gltf_light_instances(doc, s.geometry_.tree());
    bool ortho_warned = false;
    for (std::size_t i = 0; i < s.cameras_.size(); ++i) {
        const GltfCameraInstance& c = s.cameras_[i];
        const bool wanted = options.camera < 0 ? s.camera_ < 0 : c.camera == options.camera;
        if (!c.perspective && !ortho_warned && warnings != nullptr && options.camera < 0) {
            warnings->push_back(path + ": orthographic cameras are not supported; camera " +
                                std::to_string(c.camera) + " is ignored");
            ortho_warned = true;
        }
        if (wanted && c.perspective && s.camera_ < 0) s.camera_ = static_cast<int>(i);
        if (wanted && !c.perspective && options.camera >= 0) {
            throw Error(FileLoc{path}, "camera " + std::to_string(options.camera) +
                                           " is orthographic; reel renders perspective cameras");
        }
    }
    if (options.camera >= 0 && s.camera_ < 0) {
        const std::size_t n = doc.model().cameras.size();
        throw Error(FileLoc{path}, "camera " + std::to_string(options.camera) +
                                       (static_cast<std::size_t>(options.camera) >= n
                                            ? " does not exist (" + std::to_string(n) + " cameras)"
                                            : " is not used by any node of scene " +
                                                  std::to_string(s.geometry_.tree().scene())));
    }
    return s;
}

GltfPose GltfScene::pose_at(double time_s) const {
    return gltf_pose_at(*doc_, animation(), time_s);
}

FrameScene GltfScene::evaluate(double time_s) const {
    const GltfPose pose = pose_at(time_s);
    const std::vector<glm::dmat4> globals =
        geometry_.tree().global_transforms(pose.local_transforms);
    FrameScene frame;
    geometry_.evaluate(pose, globals, frame);
    add_shading(globals, frame);
    return frame;
}

FrameScene GltfScene::evaluate_posed(double time_s, RigPose& rig_pose) const {
    const GltfPose pose = pose_at(time_s);
    const std::vector<glm::dmat4> globals =
        geometry_.tree().global_transforms(pose.local_transforms);
    rig_pose = gltf_rig_pose(geometry_, pose, globals);
    FrameScene frame;
    add_shading(globals, frame);
    return frame;
}

void GltfScene::add_shading(const std::vector<glm::dmat4>& globals, FrameScene& frame) const {
    frame.materials = materials_.materials;
    frame.textures = materials_.textures;
    for (const GltfLightInstance& l : lights_) {
        frame.lights.push_back(gltf_light(*doc_, l, globals[l.node]));
    }
    if (camera_ >= 0) {
        const GltfCameraInstance& c = cameras_[camera_];
        frame.camera = gltf_camera(*doc_, c, globals[c.node]);
    }
}

}  // namespace reel
