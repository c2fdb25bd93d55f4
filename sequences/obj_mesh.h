#pragma once
// One Wavefront OBJ file as a triangle soup (tinyobjloader): polygons triangulated as fans,
// all shapes (o/g groups) concatenated in file order. Materials are not read here.

#include <string>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

// Loads `path`. Errors (reel::Error, message starting with the path): missing or unreadable
// file, parse errors, a face vertex index out of range, no triangles. tinyobjloader's warnings
// (e.g. a missing .mtl) are appended to `warnings`, one per line, when it is not null; the
// library never prints.
std::vector<Triangle> load_obj_triangles(const std::string& path,
                                         std::vector<std::string>* warnings = nullptr);

}  // namespace reel
