#pragma once
// The node hierarchy of a glTF document, checked once at load: children exist, no node has two
// parents and there are no cycles (glTF 2.0 section 3.5.3: the hierarchy is a set of disjoint
// strict trees). Per frame it turns a pose's local transforms into global (world) transforms.

#include <glm/mat4x4.hpp>
#include <vector>

#include "sequences/gltf_mesh.h"

namespace reel {

class GltfNodeTree {
  public:
    // `scene` is a glTF scene index, or -1 for doc.scene_index(). A file without scenes shows
    // every node that is nobody's child. Errors are reel::Error naming the file.
    static GltfNodeTree build(const GltfDocument& doc, int scene = -1);

    int node_count() const { return static_cast<int>(parents_.size()); }
    int scene() const { return scene_; }  // the scene shown, -1 when the file has none
    // The parent of each node, -1 for roots.
    const std::vector<int>& parents() const { return parents_; }
    // The nodes of the shown scene, depth first with parents before children, in the order of
    // the scene's root list and of each node's children (the order triangles are emitted in).
    const std::vector<int>& shown_nodes() const { return shown_; }

    // The global transform of every node (shown or not: skins may use joints outside the
    // scene) for `local_transforms` indexed like the document's nodes.
    std::vector<glm::dmat4> global_transforms(
        const std::vector<glm::dmat4>& local_transforms) const;

  private:
    int scene_ = -1;
    std::vector<int> parents_;
    std::vector<int> order_;  // every node, parents before children
    std::vector<int> shown_;
};

}  // namespace reel
