#pragma once
// Every knob of a BVH build, shared by all builders (gpu, binned-cpu, sweep, embree) so that
// their results can be compared. Field names are the job file's `bvh:` keys.

#include <string>

#include "kernels/shared/build_params.h"

namespace reel {

struct BuildSettings {
    int bins = 16;                // bins per axis over the node's centroid bounds, 4..64 (fewer for
                                  // nodes under 12 * (bins - 4) triangles: bins_for_count())
    int leaf_size = 4;            // a node of at most this many triangles is always a leaf
    int max_leaf_size = 16;       // SAH may stop splitting only at or below this size
    float k_traversal = 1.0f;     // SAH cost of visiting an inner node (K_T)
    float k_intersect = 1.0f;     // SAH cost of one ray/triangle test (K_I)
    int large_threshold = 32768;  // nodes above this many triangles use the large stage
    int small_threshold = 256;    // nodes below this many triangles are finished as whole
                                  // subtrees by one work-item (the small stage)
    int max_depth = 64;  // depth cap (root = depth 0); traversal stacks hold this many entries
    int top_bins = 64;   // bins per axis for nodes above top_bins_threshold triangles, 4..64
    int top_bins_threshold = 4096;  // see bins_for_count() in kernels/shared/build_params.h

    // Throws Error naming the key, e.g. "bvh.bins must be 4..64 (got 2)".
    void validate() const;

    // The fixed-width view the kernels and the host share.
    BuildParams to_params() const;

    // The most bins per axis a node of the small stage (fewer than small_threshold triangles)
    // bins with, by bins_for_count(): what a subtree's scratch must hold.
    int subtree_bins_max() const;
};

// `settings` once validate() has passed, for a member initializer.
inline const BuildSettings& validated(const BuildSettings& settings) {
    settings.validate();
    return settings;
}

}  // namespace reel
