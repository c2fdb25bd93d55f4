/* The children's centroid bounds of an SAH split (ChildCentroids, kernels/shared/build_types.h):
 * set empty by the split kernel, gathered by the partition's work-groups, read by emit_level
 * as the next level's binning ranges. Order keys (binning.h) let a large node's groups merge
 * theirs with integer atomics, exactly. */
#ifndef REEL_KERNEL_CHILD_CENTROIDS_H
#define REEL_KERNEL_CHILD_CENTROIDS_H

#include "../shared/build_types.h"
#include "binning.h"

REEL_INLINE void child_centroids_clear(__global ChildCentroids* cc) {
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k < 4; ++k) {
            cc->lo[side][k] = float_order_key(INFINITY);
            cc->hi[side][k] = float_order_key(-INFINITY);
        }
}

/* One group's share of a node's child centroid bounds into the node's ChildCentroids: a plain
 * store when the group is the node's only one, else integer atomics on the order keys (the
 * split kernel set them empty), an exact min/max whatever order the groups come in. */
REEL_INLINE void child_centroids_merge(__global ChildCentroids* cc, const Aabb* sides, int shared) {
    for (int side = 0; side < 2; ++side) {
        const float lo[3] = {sides[side].lo.x, sides[side].lo.y, sides[side].lo.z};
        const float hi[3] = {sides[side].hi.x, sides[side].hi.y, sides[side].hi.z};
        for (int k = 0; k < 3; ++k) {
            if (shared) {
                atomic_min(&cc->lo[side][k], float_order_key(lo[k]));
                atomic_max(&cc->hi[side][k], float_order_key(hi[k]));
            } else {
                cc->lo[side][k] = float_order_key(lo[k]);
                cc->hi[side][k] = float_order_key(hi[k]);
            }
        }
    }
}

REEL_INLINE Aabb child_centroids_side(__global const ChildCentroids* cc, int side) {
    Aabb b;
    b.lo = (f32x4)(float_from_order_key(cc->lo[side][0]), float_from_order_key(cc->lo[side][1]),
                   float_from_order_key(cc->lo[side][2]), 0.0f);
    b.hi = (f32x4)(float_from_order_key(cc->hi[side][0]), float_from_order_key(cc->hi[side][1]),
                   float_from_order_key(cc->hi[side][2]), 0.0f);
    return b;
}

#endif
