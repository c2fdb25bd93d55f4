#pragma once
// One frame's triangle soup from an input spec: what `reel bvh MESH`, the tests and the
// benchmarks build BVHs from. Dispatches to the OBJ, glTF and builtin (procedural) readers.

#include <string>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

// A spec is: a path to .obj, .gltf or .glb (extension case-insensitive), or
// "builtin:<name>[:key=value,...]" (see builtin_meshes_help()).
// Returns the triangle soup of frame `time_s` seconds (static inputs ignore time; glTF and OBJ
// files give their static geometry). Errors are reel::Error naming the file or builtin.
// Loader warnings (e.g. a missing .mtl or texture) are appended to `warnings` when not null.
std::vector<Triangle> load_triangles(const std::string& spec, double time_s = 0.0,
                                     std::vector<std::string>* warnings = nullptr);

// The builtin mesh names, in catalogue order ("sphere-field", "wave", ...), for --help and
// error messages.
std::vector<std::string> builtin_mesh_names();

}  // namespace reel
