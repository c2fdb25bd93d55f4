#include "sequences/gltf_camera.h"

#include <tiny_gltf.h>

#include <glm/gtc/constants.hpp>
#include <string>

#include "kernels/host/error.h"

namespace reel {

std::vector<GltfCameraInstance> gltf_camera_instances(const GltfDocument& doc,
                                                      const GltfNodeTree& tree) {
    const tinygltf::Model& model = doc.model();
    std::vector<GltfCameraInstance> out;
    for (int node : tree.shown_nodes()) {
        const int c = model.nodes[node].camera;
        if (c < 0) continue;
        const std::string where = "node " + std::to_string(node) + ": camera " + std::to_string(c);
        if (c >= static_cast<int>(model.cameras.size())) {
            throw Error(FileLoc{doc.path()}, where + " does not exist");
        }
        const tinygltf::Camera& cam = model.cameras[c];
        GltfCameraInstance inst{node, c, cam.type == "perspective"};
        if (inst.perspective &&
            !(cam.perspective.yfov > 0.0 && cam.perspective.yfov < glm::pi<double>())) {
            throw Error(
                FileLoc{doc.path()},
                where + ": yfov " + std::to_string(cam.perspective.yfov) + " is not in (0, pi)");
        }
        out.push_back(inst);
    }
    return out;
}

Camera gltf_camera(const GltfDocument& doc, const GltfCameraInstance& instance,
                   const glm::dmat4& node_global) {
    const tinygltf::Camera& cam = doc.model().cameras[instance.camera];
    REEL_CHECK(instance.perspective);
    Camera out;
    const glm::dvec3 position(node_global * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 forward =
        glm::normalize(glm::dvec3(node_global * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
    const glm::dvec3 up = glm::normalize(glm::dvec3(node_global * glm::dvec4(0.0, 1.0, 0.0, 0.0)));
    out.position = glm::vec3(position);
    out.look_at = glm::vec3(position + forward);
    out.up = glm::vec3(up);
    out.fov_y = static_cast<float>(glm::degrees(cam.perspective.yfov));
    if (cam.perspective.aspectRatio > 0.0)
        out.aspect = static_cast<float>(cam.perspective.aspectRatio);
    return out;
}

}  // namespace reel
