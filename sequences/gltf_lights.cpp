#include "sequences/gltf_lights.h"

#include <tiny_gltf.h>

#include <string>

#include "kernels/host/error.h"

namespace reel {

std::vector<GltfLightInstance> gltf_light_instances(const GltfDocument& doc,
                                                    const GltfNodeTree& tree) {
    const tinygltf::Model& model = doc.model();
    std::vector<GltfLightInstance> out;
    for (int node : tree.shown_nodes()) {
        const auto ext = model.nodes[node].extensions.find("KHR_lights_punctual");
        if (ext == model.nodes[node].extensions.end()) continue;
        const std::string where = "node " + std::to_string(node) + ": KHR_lights_punctual";
        const tinygltf::Value& v = ext->second;
        if (!v.IsObject() || !v.Has("light") || !v.Get("light").IsNumber()) {
            throw Error(FileLoc{doc.path()}, where + " has no light index");
        }
        const int light = v.Get("light").GetNumberAsInt();
        if (light < 0 || light >= static_cast<int>(model.lights.size())) {
            throw Error(FileLoc{doc.path()}, where + ": light " + std::to_string(light) +
                                                 " does not exist (" +
                                                 std::to_string(model.lights.size()) + " lights)");
        }
        const std::string& type = model.lights[light].type;
        if (type != "point" && type != "spot" && type != "directional") {
            throw Error(FileLoc{doc.path()},
                        "light " + std::to_string(light) + ": unknown type '" + type + "'");
        }
        out.push_back({node, light});
    }
    return out;
}

Light gltf_light(const GltfDocument& doc, const GltfLightInstance& instance,
                 const glm::dmat4& node_global) {
    const tinygltf::Light& in = doc.model().lights[instance.light];
    Light out;
    out.type = in.type == "spot"          ? LightType::spot
               : in.type == "directional" ? LightType::directional
                                          : LightType::point;
    out.position = glm::vec3(node_global * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    const glm::dvec3 dir(node_global * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    if (glm::length(dir) > 0.0) out.direction = glm::vec3(glm::normalize(dir));
    if (in.color.size() >= 3) out.color = {in.color[0], in.color[1], in.color[2]};
    out.intensity = static_cast<float>(in.intensity);
    out.inner_cone = static_cast<float>(in.spot.innerConeAngle);
    out.outer_cone = static_cast<float>(in.spot.outerConeAngle);
    return out;
}

}  // namespace reel
