#pragma once
// A glTF file ready to be evaluated at any time: the document, its prepared geometry
// (gltf_geometry.h), materials and textures (gltf_materials.h), the chosen animation
// (gltf_animation.h), camera and light instances. Everything that does not depend on time is
// read and checked once by open(); evaluate(t) poses the nodes and writes one FrameScene.
// A Sequence for the renderer is a thin wrapper (gltf_sequence.h).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sequences/frame_scene.h"
#include "sequences/gltf_animation.h"
#include "sequences/gltf_camera.h"
#include "sequences/gltf_geometry.h"
#include "sequences/gltf_lights.h"
#include "sequences/gltf_materials.h"
#include "sequences/gltf_mesh.h"
#include "sequences/rig.h"

namespace reel {

struct GltfSceneOptions {
    // The animation, by name or index (find_gltf_animation); empty: animation 0 when the file
    // has any. Only this animation applies.
    std::string animation;
    bool animate = true;  // false: the rest pose at every time, even when the file animates
    // The glTF scene shown, by name or index (find_gltf_scene); empty: the file's default
    // scene (else scene 0, else every root node when the file has no scenes).
    std::string scene;
    // The glTF camera used for FrameScene::camera; -1: the first perspective camera instance
    // of the scene, if any. A chosen camera that is missing, not instanced or orthographic is
    // an error.
    int camera = -1;
    // A texture that cannot be decoded: an error, or left out with a warning (the job's
    // `textures`; read_gltf_materials).
    BrokenTextures broken_textures = BrokenTextures::error;
};

class GltfScene {
  public:
    // Loads and prepares `path`. Loader and preparation warnings (unsupported extensions,
    // textures skipped by options.broken_textures, orthographic cameras, ...) are appended to
    // `warnings` when not null, each once. Errors are reel::Error naming the file; a scene without
    // triangles is one.
    static GltfScene open(const std::string& path, const GltfSceneOptions& options = {},
                          std::vector<std::string>* warnings = nullptr);

    const GltfDocument& document() const { return *doc_; }
    const std::string& path() const { return doc_->path(); }
    const GltfGeometry& geometry() const { return geometry_; }
    // The chosen animation, or null for a static scene.
    const GltfAnimation* animation() const { return animation_ ? &*animation_ : nullptr; }
    // The chosen animation's duration, 0 for a static scene.
    double duration_s() const { return animation_ ? animation_->duration_s() : 0.0; }
    std::size_t triangle_count() const { return geometry_.triangle_count(); }
    const std::vector<Material>& materials() const { return materials_.materials; }
    const std::vector<GltfCameraInstance>& cameras() const { return cameras_; }
    const std::vector<GltfLightInstance>& lights() const { return lights_; }

    // The node pose at `time_s` seconds (clamped to the animation's keyframes).
    GltfPose pose_at(double time_s) const;

    // The frame at `time_s`: triangles, material ids, normals and UVs where the file has them,
    // materials, textures, lights and camera (none when the file has no perspective camera).
    FrameScene evaluate(double time_s) const;

    // The same frame with the geometry left to a device (Sequence::evaluate_posed): the rig
    // pose (gltf_rig.h, for make_gltf_rig(geometry())) and everything else of evaluate().
    FrameScene evaluate_posed(double time_s, RigPose& pose) const;

  private:
    // Materials, textures, lights and camera of the frame whose node transforms are `globals`.
    void add_shading(const std::vector<glm::dmat4>& globals, FrameScene& frame) const;

    std::unique_ptr<GltfDocument> doc_;  // stable address, GltfScene stays movable
    GltfGeometry geometry_;
    GltfMaterials materials_;
    std::optional<GltfAnimation> animation_;
    std::vector<GltfCameraInstance> cameras_;
    std::vector<GltfLightInstance> lights_;
    int camera_ = -1;  // index into cameras_ of FrameScene::camera, -1 for none
};

}  // namespace reel
