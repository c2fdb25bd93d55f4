#include "sequences/gltf_primitive.h"

#include <tiny_gltf.h>

#include <cmath>
#include <numeric>
#include <string>

#include "kernels/host/error.h"
#include "sequences/gltf_accessor.h"

namespace reel {
namespace {

class PrimitiveReader {
  public:
    PrimitiveReader(const GltfDocument& doc, int mesh, int primitive)
        : model_(doc.model()),
          file_(doc.path()),
          where_("mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive) +
                 ": ") {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(FileLoc{file_}, where_ + what);
    }

    // A VEC3 attribute with exactly `count` elements, all finite.
    std::vector<glm::vec3> vec3(int accessor, std::size_t count, const std::string& name) const {
        std::vector<glm::vec3> v = read_accessor_vec3(model_, accessor, file_);
        if (v.size() != count) {
            fail(name + " has " + std::to_string(v.size()) + " elements, expected " +
                 std::to_string(count));
        }
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || !std::isfinite(v[i].z)) {
                fail(name + " " + std::to_string(i) + " is not finite");
            }
        }
        return v;
    }

    std::vector<glm::vec2> vec2(int accessor, std::size_t count, const std::string& name) const {
        const AccessorFloats f = read_accessor_floats(model_, accessor, file_);
        if (f.components != 2) fail(name + " is not a VEC2 accessor");
        if (f.count() != count) {
            fail(name + " has " + std::to_string(f.count()) + " elements, expected " +
                 std::to_string(count));
        }
        std::vector<glm::vec2> v(count);
        for (std::size_t i = 0; i < count; ++i) v[i] = {f.values[2 * i], f.values[2 * i + 1]};
        return v;
    }

    // JOINTS_n / WEIGHTS_n pairs, 4 influences each, interleaved per vertex.
    void read_influences(const tinygltf::Primitive& prim, GltfPrimitiveData& out) const {
        const std::size_t count = out.positions.size();
        int sets = 0;
        while (prim.attributes.count("JOINTS_" + std::to_string(sets)) > 0) ++sets;
        if (sets == 0) return;
        out.influence_count = 4 * sets;
        out.joints.assign(count * out.influence_count, 0);
        out.weights.assign(count * out.influence_count, 0.0f);
        for (int s = 0; s < sets; ++s) {
            const std::string jn = "JOINTS_" + std::to_string(s);
            const std::string wn = "WEIGHTS_" + std::to_string(s);
            const auto w_it = prim.attributes.find(wn);
            if (w_it == prim.attributes.end()) fail(jn + " has no " + wn);
            const int j_acc = prim.attributes.at(jn);
            if (j_acc >= 0 && j_acc < static_cast<int>(model_.accessors.size()) &&
                model_.accessors[j_acc].type != TINYGLTF_TYPE_VEC4) {
                fail(jn + " is not a VEC4 accessor");
            }
            const std::vector<std::uint32_t> joints = read_accessor_uints(model_, j_acc, file_);
            const AccessorFloats weights = read_accessor_floats(model_, w_it->second, file_);
            if (weights.components != 4) fail(wn + " is not a VEC4 accessor");
            if (joints.size() != 4 * count || weights.count() != count) {
                fail(jn + " and " + wn + " have " + std::to_string(joints.size() / 4) + " and " +
                     std::to_string(weights.count()) + " elements, expected " +
                     std::to_string(count));
            }
            for (std::size_t v = 0; v < count; ++v) {
                for (int k = 0; k < 4; ++k) {
                    const std::size_t slot = v * out.influence_count + 4 * s + k;
                    out.joints[slot] = joints[4 * v + k];
                    out.weights[slot] = weights.values[4 * v + k];
                }
            }
        }
        // Exporters round weights; the spec asks for a sum of 1, so restore it.
        for (std::size_t v = 0; v < count; ++v) {
            float* w = &out.weights[v * out.influence_count];
            double sum = 0.0;
            for (int k = 0; k < out.influence_count; ++k) {
                if (!(w[k] >= 0.0f) || !std::isfinite(w[k])) {
                    fail("vertex " + std::to_string(v) + " has joint weight " +
                         std::to_string(w[k]) + " (weights must be finite and not negative)");
                }
                sum += w[k];
            }
            for (int k = 0; k < out.influence_count; ++k) {
                if (sum > 0.0) w[k] = static_cast<float>(w[k] / sum);
                if (w[k] > 0.0f) {
                    out.joint_limit =
                        std::max(out.joint_limit, out.joints[v * out.influence_count + k] + 1);
                }
            }
        }
    }

    const tinygltf::Model& model_;
    const std::string& file_;
    std::string where_;
};

}  // namespace

std::optional<GltfPrimitiveData> read_gltf_primitive(const GltfDocument& doc, int mesh,
                                                     int primitive) {
    const tinygltf::Model& model = doc.model();
    const tinygltf::Primitive& prim = model.meshes[mesh].primitives[primitive];
    const PrimitiveReader r(doc, mesh, primitive);
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        return std::nullopt;  // points and lines have no surface
    }
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) return std::nullopt;  // spec: skip such primitives

    GltfPrimitiveData out;
    out.mesh = mesh;
    out.primitive = primitive;
    out.material = prim.material;
    if (out.material >= static_cast<int>(model.materials.size())) {
        r.fail("material " + std::to_string(out.material) + " does not exist");
    }
    out.positions = read_accessor_vec3(model, position->second, doc.path());
    const std::size_t count = out.positions.size();
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3& p = out.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            r.fail("vertex " + std::to_string(i) + " is not finite");
        }
    }

    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
        if (prim.indices < static_cast<int>(model.accessors.size()) &&
            model.accessors[prim.indices].type != TINYGLTF_TYPE_SCALAR) {
            r.fail("indices accessor is not SCALAR");
        }
        order = read_accessor_uints(model, prim.indices, doc.path());
    } else {
        order.resize(count);
        std::iota(order.begin(), order.end(), 0u);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES && order.size() % 3 != 0) {
        r.fail(std::to_string(order.size()) + " vertices do not make whole triangles");
    }
    out.indices = triangle_list_indices(mode, order);
    for (std::uint32_t i : out.indices) {
        if (i >= count) {
            r.fail("index " + std::to_string(i) + " out of range (" + std::to_string(count) +
                   " vertices)");
        }
    }

    if (const auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
        out.normals = r.vec3(n->second, count, "NORMAL");
    }
    if (const auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end()) {
        out.uvs = r.vec2(uv->second, count, "TEXCOORD_0");
    }
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        const std::string name = "morph target " + std::to_string(t);
        std::vector<glm::vec3> dp, dn;
        if (const auto a = prim.targets[t].find("POSITION"); a != prim.targets[t].end()) {
            dp = r.vec3(a->second, count, name + " POSITION");
        }
        if (const auto a = prim.targets[t].find("NORMAL"); a != prim.targets[t].end()) {
            if (!out.normals.empty()) dn = r.vec3(a->second, count, name + " NORMAL");
        }
        out.position_deltas.push_back(std::move(dp));
        out.normal_deltas.push_back(std::move(dn));
    }
    r.read_influences(prim, out);
    return out;
}

}  // namespace reel
