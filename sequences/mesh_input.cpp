#include "sequences/mesh_input.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "kernels/host/error.h"
#include "sequences/builtin_meshes.h"
#include "sequences/gltf_mesh.h"
#include "sequences/obj_mesh.h"

namespace reel {

std::vector<Triangle> load_triangles(const std::string& spec, double time_s,
                                     std::vector<std::string>* warnings) {
    if (spec.rfind("builtin:", 0) == 0) {
        return builtin_triangles(parse_builtin_spec(spec), time_s);
    }
    std::string ext = std::filesystem::path(spec).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return load_obj_triangles(spec, warnings);
    if (ext == ".gltf" || ext == ".glb") return load_gltf_triangles(spec, warnings);
    std::string names;
    for (const std::string& n : builtin_mesh_names()) names += (names.empty() ? "" : ", ") + n;
    throw Error(FileLoc{spec},
                "unsupported mesh input (expected a .obj, .gltf or .glb file, or "
                "builtin:<name> with name one of " +
                    names + ")");
}

std::vector<std::string> builtin_mesh_names() {
    std::vector<std::string> names;
    for (const BuiltinMeshInfo& info : builtin_meshes()) names.push_back(info.name);
    return names;
}

}  // namespace reel
