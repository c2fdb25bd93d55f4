#include "sequences/gltf_geometry.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "kernels/host/error.h"

namespace reel {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw Error(FileLoc{file}, what);
}

// The vertices of one primitive instance after morphing and transforming.
struct WorldVertices {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // empty when the primitive has none
    std::vector<char> mirrored;      // per vertex (skinned), or one entry (rigid)
};

// Maps a normal like the inverse transpose of m's upper 3x3 does, up to a positive factor: the
// cofactor matrix is det(m) times the inverse transpose, so its columns times sign(det) give
// the direction without dividing by a determinant that may be 0.
glm::dvec3 transform_normal(const glm::dmat4& m, const glm::dvec3& n) {
    const glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]);
    const glm::dvec3 x = glm::cross(c1, c2), y = glm::cross(c2, c0), z = glm::cross(c0, c1);
    const double det = glm::dot(c0, x);
    const glm::dvec3 r = (det < 0.0 ? -1.0 : 1.0) * (x * n.x + y * n.y + z * n.z);
    const double len = glm::length(r);
    return len > 0.0 ? r / len : glm::dvec3(0.0);
}

bool mirrors(const glm::dmat4& m) { return glm::determinant(glm::dmat3(m)) < 0.0; }

f32x4 to_f32x4(const glm::vec3& v) { return {v.x, v.y, v.z, 0.0f}; }

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    const double len = glm::length(n);
    return len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Morphs, then skins or places the vertices of `prim` (glTF 2.0 sections 3.7.2.2 and 3.7.3).
void transform_vertices(const GltfPrimitiveData& prim, const std::vector<double>& weights,
                        const glm::dmat4& node_global, const std::vector<glm::dmat4>* joints,
                        WorldVertices& out) {
    const std::size_t n = prim.vertex_count();
    const bool has_normals = !prim.normals.empty();
    out.positions.resize(n);
    out.normals.resize(has_normals ? n : 0);
    const bool skinned = joints != nullptr && prim.influence_count > 0;
    out.mirrored.assign(skinned ? n : 1, skinned ? 0 : mirrors(node_global));

    std::vector<std::size_t> active;  // morph targets with a non-zero weight
    const std::size_t targets = std::min(weights.size(), prim.position_deltas.size());
    for (std::size_t t = 0; t < targets; ++t) {
        if (weights[t] != 0.0) active.push_back(t);
    }
    for (std::size_t v = 0; v < n; ++v) {
        glm::dvec3 p(prim.positions[v]);
        glm::dvec3 nrm = has_normals ? glm::dvec3(prim.normals[v]) : glm::dvec3(0.0);
        for (std::size_t t : active) {
            if (!prim.position_deltas[t].empty()) {
                p += weights[t] * glm::dvec3(prim.position_deltas[t][v]);
            }
            if (has_normals && !prim.normal_deltas[t].empty()) {
                nrm += weights[t] * glm::dvec3(prim.normal_deltas[t][v]);
            }
        }
        const glm::dmat4* m = &node_global;
        glm::dmat4 blended(0.0);
        if (skinned) {
            // skin matrix = sum of weight_k * joint matrix of joint_k (section 3.7.3.3)
            double total = 0.0;
            for (int k = 0; k < prim.influence_count; ++k) {
                const std::size_t slot = v * prim.influence_count + k;
                const double w = prim.weights[slot];
                if (w == 0.0) continue;
                blended += w * (*joints)[prim.joints[slot]];
                total += w;
            }
            if (total > 0.0) m = &blended;  // an unweighted vertex stays with its node
            out.mirrored[v] = mirrors(*m);
        }
        out.positions[v] = glm::vec3(*m * glm::dvec4(p, 1.0));
        if (has_normals) out.normals[v] = glm::vec3(transform_normal(*m, nrm));
    }
}

}  // namespace

GltfGeometry GltfGeometry::prepare(const GltfDocument& doc, int scene) {
    const tinygltf::Model& model = doc.model();
    GltfGeometry g;
    g.tree_ = GltfNodeTree::build(doc, scene);
    g.skins_ = read_gltf_skins(doc);
    g.default_material_id_ = static_cast<std::uint32_t>(model.materials.size());
    // Per mesh: its first prepared primitive and how many, once read.
    std::vector<std::pair<std::size_t, std::size_t>> mesh_range(model.meshes.size(), {0, SIZE_MAX});
    for (int node_index : g.tree_.shown_nodes()) {
        const tinygltf::Node& node = model.nodes[node_index];
        if (node.mesh < 0) continue;
        if (node.mesh >= static_cast<int>(model.meshes.size())) {
            fail(doc.path(), "mesh " + std::to_string(node.mesh) + " does not exist");
        }
        auto& range = mesh_range[node.mesh];
        if (range.second == SIZE_MAX) {
            range.first = g.primitives_.size();
            const std::size_t count = model.meshes[node.mesh].primitives.size();
            for (std::size_t p = 0; p < count; ++p) {
                std::optional<GltfPrimitiveData> prim =
                    read_gltf_primitive(doc, node.mesh, static_cast<int>(p));
                if (prim) g.primitives_.push_back(std::move(*prim));
            }
            range.second = g.primitives_.size() - range.first;
        }
        GltfMeshInstance inst;
        inst.node = node_index;
        inst.mesh = node.mesh;
        inst.skin = node.skin;
        inst.default_weights = model.meshes[node.mesh].weights;
        inst.first_primitive = range.first;
        inst.primitive_count = range.second;
        if (inst.skin >= static_cast<int>(g.skins_.size())) {
            fail(doc.path(), "node " + std::to_string(node_index) + ": skin " +
                                 std::to_string(inst.skin) + " does not exist");
        }
        for (std::size_t p = 0; p < inst.primitive_count; ++p) {
            const GltfPrimitiveData& prim = g.primitives_[inst.first_primitive + p];
            if (inst.skin >= 0 && prim.joint_limit > g.skins_[inst.skin].joints.size()) {
                fail(doc.path(), "mesh " + std::to_string(prim.mesh) + " primitive " +
                                     std::to_string(prim.primitive) + ": joint index " +
                                     std::to_string(prim.joint_limit - 1) + " out of range (skin " +
                                     std::to_string(inst.skin) + " has " +
                                     std::to_string(g.skins_[inst.skin].joints.size()) +
                                     " joints)");
            }
            g.triangle_count_ += prim.triangle_count();
            g.has_normals_ |= !prim.normals.empty();
            g.has_uvs_ |= !prim.uvs.empty();
        }
        g.instances_.push_back(std::move(inst));
    }
    return g;
}

void GltfGeometry::evaluate(const GltfPose& pose, const std::vector<glm::dmat4>& globals,
                            FrameScene& out) const {
    REEL_CHECK(pose.morph_weights.size() == globals.size() &&
               static_cast<int>(globals.size()) == tree_.node_count());
    out.triangles.clear();
    out.material_ids.clear();
    out.normals.clear();
    out.uvs.clear();
    out.triangles.reserve(triangle_count_);
    out.material_ids.reserve(triangle_count_);
    if (has_normals_) out.normals.reserve(3 * triangle_count_);
    if (has_uvs_) out.uvs.reserve(3 * triangle_count_);

    std::vector<std::vector<glm::dmat4>> joint_matrices(skins_.size());  // computed on first use
    WorldVertices world;
    for (const GltfMeshInstance& inst : instances_) {
        const std::vector<double>& node_weights = pose.morph_weights[inst.node];
        const std::vector<double>& weights =
            node_weights.empty() ? inst.default_weights : node_weights;
        const std::vector<glm::dmat4>* joints = nullptr;
        if (inst.skin >= 0) {
            if (joint_matrices[inst.skin].empty()) {
                joint_matrices[inst.skin] = gltf_joint_matrices(skins_[inst.skin], globals);
            }
            joints = &joint_matrices[inst.skin];
        }
        for (std::size_t p = 0; p < inst.primitive_count; ++p) {
            const GltfPrimitiveData& prim = primitives_[inst.first_primitive + p];
            transform_vertices(prim, weights, globals[inst.node], joints, world);
            const bool per_vertex = world.mirrored.size() > 1;
            const std::uint32_t material = prim.material < 0
                                               ? default_material_id_
                                               : static_cast<std::uint32_t>(prim.material);
            for (std::size_t i = 0; i + 2 < prim.indices.size(); i += 3) {
                std::uint32_t v[3] = {prim.indices[i], prim.indices[i + 1], prim.indices[i + 2]};
                if (world.mirrored[per_vertex ? v[0] : 0]) std::swap(v[1], v[2]);
                const glm::vec3& a = world.positions[v[0]];
                const glm::vec3& b = world.positions[v[1]];
                const glm::vec3& c = world.positions[v[2]];
                out.triangles.push_back({to_f32x4(a), to_f32x4(b), to_f32x4(c)});
                out.material_ids.push_back(material);
                if (has_normals_) {
                    for (std::uint32_t k : v) {
                        // Flat where the primitive has no normals or a normal degenerated.
                        const glm::vec3 n =
                            world.normals.empty() ? glm::vec3(0.0f) : world.normals[k];
                        out.normals.push_back(n == glm::vec3(0.0f) ? face_normal(a, b, c) : n);
                    }
                }
                if (has_uvs_) {
                    for (std::uint32_t k : v) {
                        out.uvs.push_back(prim.uvs.empty() ? glm::vec2(0.0f) : prim.uvs[k]);
                    }
                }
            }
        }
    }
}

std::vector<Triangle> GltfGeometry::triangles(const GltfPose& pose) const {
    FrameScene scene;
    evaluate(pose, tree_.global_transforms(pose.local_transforms), scene);
    return std::move(scene.triangles);
}

}  // namespace reel
