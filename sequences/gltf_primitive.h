#pragma once
// The vertex data of one glTF mesh primitive, gathered once at load so that each frame only
// morphs, skins and transforms it (glTF 2.0 section 3.7.2): positions, normals, TEXCOORD_0,
// the triangle list, morph target deltas for POSITION and NORMAL, and joint influences.

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "sequences/gltf_mesh.h"

namespace reel {

struct GltfPrimitiveData {
    int mesh = -1;
    int primitive = -1;
    int material = -1;                   // glTF material index, -1 for the default material
    std::vector<glm::vec3> positions;    // in the mesh's space
    std::vector<glm::vec3> normals;      // one per position, or empty when NORMAL is absent
    std::vector<glm::vec2> uvs;          // TEXCOORD_0, one per position, or empty
    std::vector<std::uint32_t> indices;  // triangle list, 3 per triangle, each < positions.size()
    // Per morph target, one delta per position; an empty vector where the target lacks it.
    std::vector<std::vector<glm::vec3>> position_deltas;
    std::vector<std::vector<glm::vec3>> normal_deltas;
    // Joint influences: influence_count per vertex (4 per JOINTS_n/WEIGHTS_n pair), joints
    // indexing the skin's joint list; weights normalised to sum 1 where their sum is not 0.
    int influence_count = 0;
    std::vector<std::uint32_t> joints;
    std::vector<float> weights;
    std::uint32_t joint_limit = 0;  // 1 + the largest joint index with a non-zero weight

    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return indices.size() / 3; }
};

// Reads primitive `primitive` of mesh `mesh`. Returns nothing for primitives without a surface
// (points, lines) or without POSITION, which glTF says to skip. Errors are reel::Error naming
// the file, mesh and primitive: attribute counts that differ from POSITION's, indices out of
// range, non-finite positions or normals, negative joint weights.
std::optional<GltfPrimitiveData> read_gltf_primitive(const GltfDocument& doc, int mesh,
                                                     int primitive);

}  // namespace reel
