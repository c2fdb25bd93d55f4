#pragma once
// Reading glTF accessors into plain arrays: byteStride, matrix column padding, sparse
// substitution and normalized integers handled in one place, with bounds checked against the
// buffer. Used for POSITION and indices now; JOINTS_0/WEIGHTS_0, inverse bind matrices,
// animation samplers and morph targets read through the same functions.
//
// Errors are reel::Error naming the file and the accessor ("Box.glb: accessor 3: ...").

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace reel {

// Every element of an accessor as floats, `components` per element (SCALAR 1, VEC3 3, MAT4
// 16 in column-major order). Normalized integers map to [0, 1] / [-1, 1] as the glTF spec
// says; other integers keep their value. An accessor without a bufferView reads as zeros
// before its sparse values are applied.
struct AccessorFloats {
    int components = 0;
    std::vector<float> values;  // count * components
    std::size_t count() const { return components == 0 ? 0 : values.size() / components; }
};
AccessorFloats read_accessor_floats(const tinygltf::Model& model, int accessor,
                                    const std::string& file);

// A VEC3 accessor (positions, normals, morph deltas) as vectors.
std::vector<glm::vec3> read_accessor_vec3(const tinygltf::Model& model, int accessor,
                                          const std::string& file);

// An accessor of unsigned integers (UNSIGNED_BYTE/SHORT/INT, not normalized), flattened:
// indices (SCALAR) now, JOINTS_0 (VEC4) later.
std::vector<std::uint32_t> read_accessor_uints(const tinygltf::Model& model, int accessor,
                                               const std::string& file);

}  // namespace reel
