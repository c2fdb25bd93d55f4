#pragma once
// Structural invariants of a built Bvh (DESIGN.md "BVH layout"), checked identically for every
// builder so that a builder test only has to say "validate(...).ok".
//
// Checked, over the nodes reachable from node 0:
// - 0 triangles: the Bvh has zero nodes and no indices (an empty leaf is not allowed, as the
//   layout cannot express a leaf of 0 triangles: count == 0 means "inner node").
// - tri_indices.size() equals the triangle count; each index is in range; every triangle is
//   referenced exactly once across all reachable leaves.
// - node 0 exists when there are triangles; children (left_or_first, left_or_first + 1) are in
//   range; each node is reached at most once (no cycles, no shared subtrees); counts are >= 0.
// - boxes equal, bit for bit, the union of the children's boxes (inner node) or of
//   triangle_bounds() of the leaf's triangles. Unions use fmin/fmax, which are exact, so the
//   expected box does not depend on the order a builder merged in.
// - depth <= max_depth - 1 (root at depth 0); a leaf holds at most max_leaf_size triangles,
//   except at depth max_depth - 1, where the depth cap makes a leaf of whatever a node holds.
// Nodes that node 0 does not reach are not an error; reachable_nodes says how many it reaches.

#include <span>
#include <string>
#include <vector>

#include "bvh/build_settings.h"
#include "bvh/bvh.h"
#include "kernels/shared/primitive.h"

namespace reel {

// How many messages a report keeps; error_count still counts all of them.
inline constexpr int kMaxReportedErrors = 20;

struct ValidationReport {
    bool ok = true;
    std::vector<std::string> errors;  // the first kMaxReportedErrors messages, in check order
    int error_count = 0;              // every error found, reported or not
    int reachable_nodes = 0;          // nodes reached from node 0
    int leaves = 0;                   // reachable leaves
    int max_depth = 0;                // deepest reachable node (root = 0; 0 for an empty Bvh)
    int max_leaf_tris = 0;            // largest reachable leaf
};

ValidationReport validate(const Bvh& bvh, std::span<const Triangle> triangles,
                          const BuildSettings& settings);

// "ok" or the error count and the reported messages, one per line (for test failures and the
// CLI).
std::string to_string(const ValidationReport& report);

}  // namespace reel
