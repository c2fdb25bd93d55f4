#pragma once
// glTF 2.0 skins (section 3.7.3): joints and inverse bind matrices, and the per-frame joint
// matrices that deform a skinned mesh.
//
// The spec's rule for the skinned mesh node: "only the joint transforms are applied to the
// skinned mesh; the transform of the skinned mesh node MUST be ignored". The glTF tutorial's
// shader form, jointMatrix(j) = inverse(global(mesh node)) * global(joint j) * inverseBind(j),
// followed by the mesh node's global transform, is the same product with the mesh node
// cancelled out; reel skins straight into world space with global(joint j) * inverseBind(j).

#include <glm/mat4x4.hpp>
#include <vector>

#include "sequences/gltf_mesh.h"

namespace reel {

struct GltfSkin {
    std::vector<int> joints;               // node indices, in the order JOINTS_n refer to
    std::vector<glm::dmat4> inverse_bind;  // one per joint; identity when the file has none
    int skeleton = -1;                     // the skeleton root node, -1 when absent (a hint:
                                           // it does not change the joint matrices)
};

// Every skin of the file, checked: joints exist, the inverse bind matrices are a MAT4
// accessor with one matrix per joint. Errors are reel::Error naming the file and the skin.
std::vector<GltfSkin> read_gltf_skins(const GltfDocument& doc);

// World-space joint matrices, global(joint j) * inverse_bind[j], for `globals` indexed like
// the document's nodes (GltfNodeTree::global_transforms).
std::vector<glm::dmat4> gltf_joint_matrices(const GltfSkin& skin,
                                            const std::vector<glm::dmat4>& globals);

}  // namespace reel
