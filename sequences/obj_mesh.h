#pragma once
// One Wavefront OBJ file (tinyobjloader): polygons triangulated as fans, all shapes (o/g
// groups) concatenated in file order. load_obj_triangles() gives the bare soup (reel bvh);
// load_obj_scene() adds the .mtl materials, per-face material ids and vertex normals (the frames
// of an OBJ sequence, obj_sequence.h).

#include <string>
#include <vector>

#include "kernels/shared/primitive.h"
#include "sequences/frame_scene.h"

namespace reel {

// Loads `path`. Errors (reel::Error, message starting with the path): missing or unreadable
// file, parse errors, a face vertex index out of range, a face of fewer than 3 vertices, no
// triangles. tinyobjloader's warnings (e.g. a missing .mtl) are appended to `warnings`, one
// per line, when it is not null; the library never prints.
std::vector<Triangle> load_obj_triangles(const std::string& path,
                                         std::vector<std::string>* warnings = nullptr);

// The .mtl material statement values reel reads, mapped to a Material:
//   Kd -> base_color                      Ke -> emission
//   Ks -> specular (mean of r, g, b)      Ns -> shininess (at least 1)
//   Ni -> ior (as given; absent reads as 1, tinyobjloader's default: no bending)
//   d  -> transmission = 1 - d (Tr is 1 - d; with both, d wins, as in tinyobjloader)
//   illum 3 (ray-traced reflection) and illum 5 (the same with Fresnel) -> mirror = mean of Ks,
//     or 1 when Ks is black; reel's mirror has no Fresnel term, so 5 renders as 3
//   illum 7 (refraction with Fresnel) -> transmission 1 (glass of index Ni)
// Other illum models keep the values above; textures (map_*) are not read.
struct MtlValues {
    std::string name;
    float kd[3] = {0.8f, 0.8f, 0.8f};
    float ks[3] = {0.0f, 0.0f, 0.0f};
    float ke[3] = {0.0f, 0.0f, 0.0f};
    float ns = 1.0f;
    float ni = 1.0f;
    float d = 1.0f;
    int illum = 0;
};
Material material_from_mtl(const MtlValues& mtl);

// Loads `path` with its .mtl (from `mtllib`, relative to the OBJ's folder) as a scene without
// lights or camera: triangles, one material id per triangle, the .mtl's materials in file
// order (material_from_mtl) plus a grey "default" one for faces without usemtl, and 3 vertex
// normals per triangle when the file has vn for any face (corners without one take the face's
// geometric normal; no vn at all leaves normals empty). Errors and warnings as above; a missing
// .mtl or an unknown usemtl name is a warning and those faces use the default material.
FrameScene load_obj_scene(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace reel
