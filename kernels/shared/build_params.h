#ifndef REEL_SHARED_BUILD_PARAMS_H
#define REEL_SHARED_BUILD_PARAMS_H
/* The device view of reel::BuildSettings (bvh/build_settings.h). */

#include "cl_compat.h"

#define REEL_SETTINGS_BINS_LIMIT 64
#define REEL_MAX_DEPTH_LIMIT 64

typedef struct BuildParams {
    i32 bins;
    i32 leaf_size;
    i32 max_leaf_size;
    i32 max_depth;
    float k_traversal;
    float k_intersect;
    i32 large_threshold;
    i32 small_threshold;
    i32 top_bins; /* bins per axis for nodes above top_bins_threshold triangles */
    i32 top_bins_threshold;
    i32 pad0, pad1;
} BuildParams;

REEL_STATIC_ASSERT(sizeof(BuildParams) == 48, build_params_is_48_bytes);

/* How many bins a node of `count` triangles is binned into. The nodes near the root decide
 * most of the SAH cost and are few, so finer bins there cost little. Small nodes get fewer
 * bins, 4 + count / 12, after Embree's BinMapping (4 + count / 20): a node of 40 triangles
 * has little to gain from 16 positions per axis, and below a few hundred triangles clearing
 * and sweeping the bins is most of a node's work. (Measured: kernels/NOTES.md, "Bins per
 * node".) */
REEL_INLINE i32 bins_for_count(i32 count, BuildParams p) {
    if (count > p.top_bins_threshold) return p.top_bins;
    const i32 scaled = 4 + count / 12;
    return scaled < p.bins ? scaled : p.bins;
}

/* What a split's child of `count` triangles becomes, on the device (kernels/build/plan.h) and
 * in the binned-cpu builder alike: a leaf at once (at most leaf_size), a subtree finished after
 * the last level (under small_threshold), or a task of the next level. */
#define REEL_CHILD_LEAF 0
#define REEL_CHILD_SUBTREE 1
#define REEL_CHILD_TASK 2

REEL_INLINE i32 child_kind(i32 count, BuildParams p) {
    return count <= p.leaf_size
               ? REEL_CHILD_LEAF
               : (count < p.small_threshold ? REEL_CHILD_SUBTREE : REEL_CHILD_TASK);
}

#endif
