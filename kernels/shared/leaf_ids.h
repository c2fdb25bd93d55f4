#ifndef REEL_SHARED_LEAF_IDS_H
#define REEL_SHARED_LEAF_IDS_H
/* A leaf's output: its triangle ids copied out sorted, and its box. The copy's source order is
 * that of the partition that made the leaf, which need not be deterministic (the device's
 * atomic reservations); the leaf's set of ids is, so sorted ids give the same bytes every run.
 * Used by the device's finalize_leaves (kernels/build/finalize.h) and by the small stage's
 * leaves (subtree.h), which the binned-cpu builder runs too. */

#include "aabb.h"

/* An insertion sort while copying: leaves hold a handful of ids. */
REEL_INLINE void copy_ids_sorted(REEL_GLOBAL i32* dst, REEL_GLOBAL const i32* src, i32 count) {
    for (i32 k = 0; k < count; ++k) {
        const i32 id = src[k];
        i32 j = k;
        while (j > 0 && dst[j - 1] > id) {
            dst[j] = dst[j - 1];
            --j;
        }
        dst[j] = id;
    }
}

REEL_INLINE Aabb boxes_union(REEL_GLOBAL const Aabb* boxes, i32 count) {
    Aabb box = aabb_empty();
    for (i32 k = 0; k < count; ++k) box = aabb_union(box, boxes[k]);
    return box;
}

#endif
