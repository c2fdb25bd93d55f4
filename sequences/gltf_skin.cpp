#include "sequences/gltf_skin.h"

#include <tiny_gltf.h>

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "kernels/host/error.h"
#include "sequences/gltf_accessor.h"

namespace reel {

std::vector<GltfSkin> read_gltf_skins(const GltfDocument& doc) {
    const tinygltf::Model& model = doc.model();
    std::vector<GltfSkin> skins;
    for (std::size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& in = model.skins[s];
        const std::string where = "skin " + std::to_string(s) + ": ";
        auto fail = [&](const std::string& what) {
            throw Error(FileLoc{doc.path()}, where + what);
        };
        GltfSkin skin;
        skin.joints = in.joints;
        skin.skeleton = in.skeleton;
        if (skin.joints.empty()) fail("has no joints");
        for (int j : skin.joints) {
            if (j < 0 || j >= static_cast<int>(model.nodes.size())) {
                fail("joint node " + std::to_string(j) + " does not exist");
            }
        }
        if (skin.skeleton >= static_cast<int>(model.nodes.size())) {
            fail("skeleton node " + std::to_string(skin.skeleton) + " does not exist");
        }
        skin.inverse_bind.assign(skin.joints.size(), glm::dmat4(1.0));
        if (in.inverseBindMatrices >= 0) {
            const AccessorFloats m =
                read_accessor_floats(model, in.inverseBindMatrices, doc.path());
            if (m.components != 16) fail("inverseBindMatrices is not a MAT4 accessor");
            if (m.count() < skin.joints.size()) {
                fail("inverseBindMatrices has " + std::to_string(m.count()) + " matrices for " +
                     std::to_string(skin.joints.size()) + " joints");
            }
            for (std::size_t j = 0; j < skin.joints.size(); ++j) {
                for (int k = 0; k < 16; ++k) {
                    const float v = m.values[16 * j + k];
                    if (!std::isfinite(v)) {
                        fail("inverse bind matrix " + std::to_string(j) + " is not finite");
                    }
                    glm::value_ptr(skin.inverse_bind[j])[k] = v;  // both column-major
                }
            }
        }
        skins.push_back(std::move(skin));
    }
    return skins;
}

std::vector<glm::dmat4> gltf_joint_matrices(const GltfSkin& skin,
                                            const std::vector<glm::dmat4>& globals) {
    std::vector<glm::dmat4> out(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        REEL_CHECK(skin.joints[j] >= 0 && skin.joints[j] < static_cast<int>(globals.size()));
        out[j] = globals[skin.joints[j]] * skin.inverse_bind[j];
    }
    return out;
}

}  // namespace reel
