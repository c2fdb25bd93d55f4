#include "sequences/gltf_rig.h"

#include <algorithm>

#include "kernels/host/error.h"

namespace reel {
namespace {

f32x4 to_f32x4(const glm::vec3& v) { return {v.x, v.y, v.z, 0.0f}; }

template <typename T>
std::uint32_t u32_size(const std::vector<T>& v) {
    REEL_CHECK(v.size() <= UINT32_MAX);
    return static_cast<std::uint32_t>(v.size());
}

// Morph targets of a primitive as the host path counts them: a target's normal delta only
// applies alongside its (maybe empty) position slot.
std::size_t target_count(const GltfPrimitiveData& prim) { return prim.position_deltas.size(); }

// Weight slots of an instance: enough for the primitive with the most targets.
std::size_t instance_targets(const GltfGeometry& g, const GltfMeshInstance& inst) {
    std::size_t targets = 0;
    for (std::size_t p = 0; p < inst.primitive_count; ++p)
        targets = std::max(targets, target_count(g.primitives()[inst.first_primitive + p]));
    return targets;
}

// Per primitive: where its source vertices, deltas and influences start in the rig.
struct PrimitiveSlots {
    std::uint32_t first_source = 0, first_delta = 0, first_influence = 0;
};

std::vector<PrimitiveSlots> add_sources(const GltfGeometry& g, Rig& rig) {
    const bool normals = g.has_normals();
    std::vector<PrimitiveSlots> slots;
    for (const GltfPrimitiveData& prim : g.primitives()) {
        PrimitiveSlots s;
        s.first_source = u32_size(rig.positions);
        s.first_delta = u32_size(rig.position_deltas);
        s.first_influence = u32_size(rig.weights);
        const std::size_t n = prim.vertex_count();
        for (std::size_t v = 0; v < n; ++v) {
            rig.positions.push_back(to_f32x4(prim.positions[v]));
            if (normals)
                rig.normals.push_back(prim.normals.empty() ? f32x4{} : to_f32x4(prim.normals[v]));
        }
        for (std::size_t t = 0; t < target_count(prim); ++t) {
            const std::vector<glm::vec3>& dp = prim.position_deltas[t];
            const std::vector<glm::vec3>* dn =
                t < prim.normal_deltas.size() && !prim.normal_deltas[t].empty()
                    ? &prim.normal_deltas[t]
                    : nullptr;
            for (std::size_t v = 0; v < n; ++v) {
                rig.position_deltas.push_back(dp.empty() ? f32x4{} : to_f32x4(dp[v]));
                if (normals) rig.normal_deltas.push_back(dn ? to_f32x4((*dn)[v]) : f32x4{});
            }
        }
        rig.joints.insert(rig.joints.end(), prim.joints.begin(), prim.joints.end());
        rig.weights.insert(rig.weights.end(), prim.weights.begin(), prim.weights.end());
        slots.push_back(s);
    }
    return slots;
}

// The first matrix slot of each skin's joints (after one slot per instance).
std::vector<std::uint32_t> skin_matrix_slots(const GltfGeometry& g, std::size_t* total) {
    std::vector<std::uint32_t> first;
    std::size_t next = g.instances().size();
    for (const GltfSkin& skin : g.skins()) {
        first.push_back(static_cast<std::uint32_t>(next));
        next += skin.joints.size();
    }
    *total = next;
    return first;
}

}  // namespace

std::size_t Rig::static_bytes() const {
    auto bytes = [](const auto& v) { return v.size() * sizeof(v[0]); };
    return bytes(pieces) + bytes(output_piece) + bytes(positions) + bytes(normals) +
           bytes(position_deltas) + bytes(normal_deltas) + bytes(joints) + bytes(weights) +
           bytes(triangles) + bytes(material_ids) + bytes(uvs);
}

RigMatrix to_rig_matrix(const glm::dmat4& m) {
    // glm is column-major: m[c][r].
    auto row = [&](int r) {
        return f32x4{static_cast<float>(m[0][r]), static_cast<float>(m[1][r]),
                     static_cast<float>(m[2][r]), static_cast<float>(m[3][r])};
    };
    return {row(0), row(1), row(2)};
}

Rig make_gltf_rig(const GltfGeometry& g) {
    Rig rig;
    const std::vector<PrimitiveSlots> prim_slots = add_sources(g, rig);
    const std::vector<std::uint32_t> skin_slots = skin_matrix_slots(g, &rig.matrix_count);
    const std::uint32_t default_material = g.default_material_id();
    for (std::size_t i = 0; i < g.instances().size(); ++i) {
        const GltfMeshInstance& inst = g.instances()[i];
        const std::uint32_t first_weight = static_cast<std::uint32_t>(rig.weight_count);
        rig.weight_count += instance_targets(g, inst);
        for (std::size_t p = 0; p < inst.primitive_count; ++p) {
            const std::size_t prim_index = inst.first_primitive + p;
            const GltfPrimitiveData& prim = g.primitives()[prim_index];
            const PrimitiveSlots& s = prim_slots[prim_index];
            const bool skinned = inst.skin >= 0 && prim.influence_count > 0;
            RigPiece piece{};
            piece.first_source = s.first_source;
            piece.first_output = u32_size(rig.output_piece);
            piece.vertex_count = static_cast<std::uint32_t>(prim.vertex_count());
            piece.node_matrix = static_cast<std::uint32_t>(i);
            piece.first_joint = skinned ? skin_slots[inst.skin] : 0;
            piece.influences = skinned ? static_cast<std::uint32_t>(prim.influence_count) : 0;
            piece.first_influence = s.first_influence;
            piece.targets = static_cast<std::uint32_t>(target_count(prim));
            piece.first_delta = s.first_delta;
            piece.first_weight = first_weight;
            piece.has_normals = prim.normals.empty() ? 0 : 1;
            const std::uint32_t piece_index = u32_size(rig.pieces);
            rig.pieces.push_back(piece);
            rig.output_piece.insert(rig.output_piece.end(), prim.vertex_count(), piece_index);
            if (g.has_uvs()) {
                for (std::size_t v = 0; v < prim.vertex_count(); ++v)
                    rig.uvs.push_back(prim.uvs.empty() ? glm::vec2(0.0f) : prim.uvs[v]);
            }
            const std::uint32_t material =
                prim.material < 0 ? default_material : static_cast<std::uint32_t>(prim.material);
            for (std::size_t k = 0; k + 2 < prim.indices.size(); k += 3) {
                rig.triangles.push_back({piece.first_output + prim.indices[k],
                                         piece.first_output + prim.indices[k + 1],
                                         piece.first_output + prim.indices[k + 2], 0u});
                rig.material_ids.push_back(material);
            }
        }
    }
    REEL_CHECK(rig.triangles.size() == g.triangle_count());
    return rig;
}

RigPose gltf_rig_pose(const GltfGeometry& g, const GltfPose& pose,
                      const std::vector<glm::dmat4>& globals) {
    REEL_CHECK(pose.morph_weights.size() == globals.size());
    RigPose out;
    out.matrices.reserve(g.instances().size());
    for (const GltfMeshInstance& inst : g.instances()) {
        out.matrices.push_back(to_rig_matrix(globals[inst.node]));
        const std::vector<double>& node_weights = pose.morph_weights[inst.node];
        const std::vector<double>& weights =
            node_weights.empty() ? inst.default_weights : node_weights;
        const std::size_t targets = instance_targets(g, inst);
        for (std::size_t t = 0; t < targets; ++t)
            out.weights.push_back(t < weights.size() ? static_cast<float>(weights[t]) : 0.0f);
    }
    for (const GltfSkin& skin : g.skins())
        for (const glm::dmat4& m : gltf_joint_matrices(skin, globals))
            out.matrices.push_back(to_rig_matrix(m));
    return out;
}

}  // namespace reel
