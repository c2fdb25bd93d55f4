#include "bvh/tree_stats.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace reel {
namespace {

double surface_area(const BvhNode& n) {
    // double: extents near FLT_MAX or below 1e-19 would overflow or underflow a float product.
    const double dx = static_cast<double>(n.max_x) - n.min_x;
    const double dy = static_cast<double>(n.max_y) - n.min_y;
    const double dz = static_cast<double>(n.max_z) - n.min_z;
    return 2.0 * (dx * dy + dy * dz + dz * dx);
}

// Calls visit(node, depth) on every node reachable from node 0, each at most once. Defensive
// about indices, so that stats of a broken tree (validate() reports it) still terminate.
template <typename Visit>
void for_each_reachable(const Bvh& bvh, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    std::vector<std::uint8_t> visited(bvh.nodes.size(), 0);
    struct Item {
        std::size_t node;
        int depth;
    };
    std::vector<Item> stack{{0, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (visited[item.node]) continue;
        visited[item.node] = 1;
        const BvhNode& n = bvh.nodes[item.node];
        visit(n, item.depth);
        if (n.count != 0) continue;
        const std::int64_t left = n.left_or_first;
        if (left < 0 || left + 1 >= static_cast<std::int64_t>(bvh.nodes.size())) continue;
        stack.push_back({static_cast<std::size_t>(left) + 1, item.depth + 1});
        stack.push_back({static_cast<std::size_t>(left), item.depth + 1});
    }
}

}  // namespace

double sah_cost(const Bvh& bvh, const BuildSettings& settings) {
    if (bvh.nodes.empty()) return 0.0;
    const double root_area = surface_area(bvh.nodes[0]);
    const bool flat = !(root_area > 0.0);
    double cost = 0.0;
    for_each_reachable(bvh, [&](const BvhNode& n, int) {
        const double ratio = flat ? 1.0 : surface_area(n) / root_area;
        cost += n.count > 0 ? settings.k_intersect * static_cast<double>(n.count) * ratio
                            : settings.k_traversal * ratio;
    });
    return cost;
}

TreeStats tree_stats(const Bvh& bvh, const BuildSettings& settings) {
    TreeStats s;
    for_each_reachable(bvh, [&](const BvhNode& n, int depth) {
        ++s.nodes;
        s.max_depth = std::max(s.max_depth, depth);
        if (n.count > 0) {
            ++s.leaves;
            s.triangles += n.count;
            s.max_leaf_tris = std::max(s.max_leaf_tris, static_cast<int>(n.count));
        }
    });
    s.avg_leaf_tris = s.leaves > 0 ? static_cast<double>(s.triangles) / s.leaves : 0.0;
    s.sah_cost = sah_cost(bvh, settings);
    return s;
}

}  // namespace reel
