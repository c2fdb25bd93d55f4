#pragma once
// glTF cameras (section 3.10) as reel's Camera: a camera looks down its node's local -Z with
// +Y up (section 3.10.1), so position, look_at and up come from the node's global transform at
// the frame's pose (animated camera nodes move with their animation). Perspective only:
// yfov becomes fov_y in degrees, and aspectRatio, when given, the aspect.

#include <glm/mat4x4.hpp>
#include <vector>

#include "sequences/frame_scene.h"
#include "sequences/gltf_mesh.h"
#include "sequences/gltf_node_tree.h"

namespace reel {

// A node of the shown scene that carries a camera.
struct GltfCameraInstance {
    int node = -1;
    int camera = -1;  // index into the file's cameras
    bool perspective = false;
};

// Every camera instance of the shown scene, in scene order. Errors (a camera that does not
// exist, a perspective camera with yfov <= 0) are reel::Error naming the file.
std::vector<GltfCameraInstance> gltf_camera_instances(const GltfDocument& doc,
                                                      const GltfNodeTree& tree);

// The camera of `instance` (perspective) at its node's global transform.
Camera gltf_camera(const GltfDocument& doc, const GltfCameraInstance& instance,
                   const glm::dmat4& node_global);

}  // namespace reel
