#pragma once
// The host side of a rig (kernels/shared/rig_types.h): the data a device kernel needs to pose
// a scene's geometry, split into what never changes (Rig, uploaded once) and what does
// (RigPose, uploaded per frame). A sequence that has a rig (Sequence::rig()) lets the renderer
// pose its triangles on the device (renderer/trace/device_rig.h) instead of uploading them.

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <vector>

#include "kernels/shared/primitive.h"
#include "kernels/shared/rig_types.h"

namespace reel {

struct Rig {
    std::vector<RigPiece> pieces;
    std::vector<std::uint32_t> output_piece;  // the piece of each output vertex
    // Per source vertex, in the mesh's space (w = 0).
    std::vector<f32x4> positions;
    std::vector<f32x4> normals;  // empty when no piece has normals
    // Morph target deltas, laid out as RigPiece::first_delta says; normal_deltas is empty
    // when normals is (else it matches position_deltas, zeros where a target has none).
    std::vector<f32x4> position_deltas, normal_deltas;
    // Joint influences, laid out as RigPiece::first_influence says.
    std::vector<std::uint32_t> joints;
    std::vector<float> weights;
    std::vector<RigTriangle> triangles;
    std::vector<std::uint32_t> material_ids;  // one per triangle
    std::vector<glm::vec2> uvs;               // per output vertex; empty when the scene has none
    std::size_t matrix_count = 0;             // RigPose::matrices.size() of every pose
    std::size_t weight_count = 0;             // RigPose::weights.size() of every pose

    std::size_t output_vertices() const { return output_piece.size(); }
    bool has_normals() const { return !normals.empty(); }
    bool has_uvs() const { return !uvs.empty(); }
    // Bytes uploaded once (what the host path would otherwise send every frame is
    // triangles.size() * sizeof(Triangle) plus attributes).
    std::size_t static_bytes() const;
};

// Everything that changes from frame to frame: the node and joint matrices and morph weights.
struct RigPose {
    std::vector<RigMatrix> matrices;
    std::vector<float> weights;

    std::size_t bytes() const {
        return matrices.size() * sizeof(RigMatrix) + weights.size() * sizeof(float);
    }
};

// The affine part of `m` (column-major glm, w row ignored) as three float rows.
RigMatrix to_rig_matrix(const glm::dmat4& m);

}  // namespace reel
