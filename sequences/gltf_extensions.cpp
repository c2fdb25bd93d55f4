#include "sequences/gltf_extensions.h"

#include <tiny_gltf.h>

#include <algorithm>

#include "kernels/host/error.h"

namespace reel {
namespace {

bool supported(const std::string& name) {
    const std::vector<std::string>& s = supported_gltf_extensions();
    return std::find(s.begin(), s.end(), name) != s.end();
}

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

const std::vector<std::string>& supported_gltf_extensions() {
    static const std::vector<std::string> names = {
        "KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_ior",
        "KHR_materials_emissive_strength", "KHR_mesh_quantization"};
    return names;
}

std::vector<std::string> ignored_gltf_extensions(const GltfDocument& doc) {
    std::vector<std::string> out;
    for (const std::string& name : doc.model().extensionsUsed) {
        if (!supported(name) && std::find(out.begin(), out.end(), name) == out.end()) {
            out.push_back(name);
        }
    }
    return out;
}

void check_gltf_extensions(const GltfDocument& doc, std::vector<std::string>* warnings) {
    std::vector<std::string> required;
    for (const std::string& name : doc.model().extensionsRequired) {
        if (!supported(name)) required.push_back(name);
    }
    if (!required.empty()) {
        throw Error(FileLoc{doc.path()},
                    "requires glTF extensions that reel does not support: " + join(required));
    }
    const std::vector<std::string> ignored = ignored_gltf_extensions(doc);
    if (!ignored.empty() && warnings != nullptr) {
        warnings->push_back(doc.path() +
                            ": ignoring unsupported glTF extensions: " + join(ignored));
    }
}

}  // namespace reel
