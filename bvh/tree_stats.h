#pragma once
// Quality metrics of a built Bvh, the same for every builder: the SAH cost that the CSV's
// sah_cost column and `reel bvh` report, and the shape counters next to it.

#include "bvh/build_settings.h"
#include "bvh/bvh.h"

namespace reel {

// The SAH cost of the whole tree under the builders' cost model (DESIGN.md):
//   sum over inner nodes of K_T * A(n) / A(root) + sum over leaves of K_I * count * A(n) / A(root)
// with A the surface area, computed in double from the nodes' float boxes. Counts the nodes
// reachable from node 0. If A(root) == 0 (every triangle on one point), every A(n) / A(root)
// is taken as 1, so the cost counts K_T per inner node and K_I per triangle. 0 for an empty
// Bvh.
double sah_cost(const Bvh& bvh, const BuildSettings& settings);

// Shape of the tree over the nodes reachable from node 0 (all zero for an empty Bvh).
struct TreeStats {
    int triangles = 0;  // sum of the leaves' counts
    int nodes = 0;      // reachable nodes, inner and leaf
    int leaves = 0;
    int max_depth = 0;  // deepest node, root = 0
    int max_leaf_tris = 0;
    double avg_leaf_tris = 0;  // triangles / leaves
    double sah_cost = 0;       // as sah_cost()
};

TreeStats tree_stats(const Bvh& bvh, const BuildSettings& settings);

}  // namespace reel
