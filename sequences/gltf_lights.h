#pragma once
// KHR_lights_punctual lights as reel's Light: point, spot and directional, placed by their
// node's global transform at the frame's pose. A light shines down its node's local -Z; colour
// and intensity are taken as given (candela for point and spot, lux for directional), spot
// cone angles in radians. `range` is not modelled (lights reach infinitely far, as the
// extension allows).

#include <glm/mat4x4.hpp>
#include <vector>

#include "sequences/frame_scene.h"
#include "sequences/gltf_mesh.h"
#include "sequences/gltf_node_tree.h"

namespace reel {

// A node of the shown scene that carries a KHR_lights_punctual light.
struct GltfLightInstance {
    int node = -1;
    int light = -1;  // index into the extension's lights
};

// Every light instance of the shown scene, in scene order. Errors (a light that does not
// exist, an unknown light type) are reel::Error naming the file.
std::vector<GltfLightInstance> gltf_light_instances(const GltfDocument& doc,
                                                    const GltfNodeTree& tree);

Light gltf_light(const GltfDocument& doc, const GltfLightInstance& instance,
                 const glm::dmat4& node_global);

}  // namespace reel
