#include "sequences/gltf_node_tree.h"

#include <tiny_gltf.h>

#include <string>

#include "kernels/host/error.h"

namespace reel {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw Error(FileLoc{file}, what);
}

// Appends `root` and its descendants depth first (children in their listed order).
void append_subtree(const tinygltf::Model& model, int root, std::vector<int>& out) {
    std::vector<int> stack{root};
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        out.push_back(n);
        const std::vector<int>& children = model.nodes[n].children;
        for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back(*c);
    }
}

}  // namespace

GltfNodeTree GltfNodeTree::build(const GltfDocument& doc, int scene) {
    const tinygltf::Model& model = doc.model();
    const std::string& file = doc.path();
    const int n = static_cast<int>(model.nodes.size());
    GltfNodeTree tree;
    tree.parents_.assign(n, -1);
    for (int p = 0; p < n; ++p) {
        for (int c : model.nodes[p].children) {
            if (c < 0 || c >= n) {
                fail(file, "node " + std::to_string(p) + ": child " + std::to_string(c) +
                               " does not exist (" + std::to_string(n) + " nodes)");
            }
            if (c == p) fail(file, "node " + std::to_string(p) + " is part of a cycle");
            if (tree.parents_[c] >= 0) {
                fail(file, "node " + std::to_string(c) + " is a child of both node " +
                               std::to_string(tree.parents_[c]) + " and node " + std::to_string(p));
            }
            tree.parents_[c] = p;
        }
    }
    // With one parent each, a node not reached from a root lies on a cycle.
    for (int i = 0; i < n; ++i) {
        if (tree.parents_[i] < 0) append_subtree(model, i, tree.order_);
    }
    if (static_cast<int>(tree.order_.size()) != n) {
        std::vector<bool> reached(n, false);
        for (int i : tree.order_) reached[i] = true;
        int first = 0;
        while (reached[first]) ++first;
        fail(file, "node " + std::to_string(first) + " is part of a cycle");
    }

    tree.scene_ = scene >= 0 ? scene : doc.scene_index();
    if (tree.scene_ >= static_cast<int>(model.scenes.size())) {
        fail(file, "scene " + std::to_string(tree.scene_) + " does not exist (" +
                       std::to_string(model.scenes.size()) + " scenes)");
    }
    if (tree.scene_ < 0) {
        for (int i = 0; i < n; ++i) {
            if (tree.parents_[i] < 0) append_subtree(model, i, tree.shown_);
        }
        return tree;
    }
    for (int root : model.scenes[tree.scene_].nodes) {
        if (root < 0 || root >= n) {
            fail(file, "scene " + std::to_string(tree.scene_) + ": node " + std::to_string(root) +
                           " does not exist");
        }
        if (tree.parents_[root] >= 0) {
            fail(file, "scene " + std::to_string(tree.scene_) + ": node " + std::to_string(root) +
                           " is listed as a root but is a child of node " +
                           std::to_string(tree.parents_[root]));
        }
        append_subtree(model, root, tree.shown_);
    }
    return tree;
}

std::vector<glm::dmat4> GltfNodeTree::global_transforms(
    const std::vector<glm::dmat4>& local_transforms) const {
    REEL_CHECK(local_transforms.size() == parents_.size());
    std::vector<glm::dmat4> global(local_transforms.size());
    for (int i : order_) {
        const int p = parents_[i];
        global[i] = p < 0 ? local_transforms[i] : global[p] * local_transforms[i];
    }
    return global;
}

}  // namespace reel
