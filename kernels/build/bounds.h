/* Step 0 of every build: per-triangle boxes for binning, the root box and the root's
 * centroid bounds. Two launches: prim_bounds (G groups, each reducing its share into one
 * partial) and reduce_bounds (one group over the G partials). Min/max are exact, so the
 * result does not depend on the reduction order. */
#ifndef REEL_KERNEL_BOUNDS_H
#define REEL_KERNEL_BOUNDS_H

#include "../shared/aabb.h"
#include "../shared/build_types.h"
#include "group_loop.h"

REEL_INLINE void bounds6_empty(Bounds6* b) {
    for (int k = 0; k < 6; ++k) {
        b->lo[k] = INFINITY;
        b->hi[k] = -INFINITY;
    }
}

/* Tree reduction of one Bounds6 per work-item through local memory; the result lands in
 * scratch[0]. Fixed log2(group size) iterations. */
REEL_INLINE void bounds6_reduce_group(__local Bounds6* scratch, Bounds6 mine) {
    const int lid = (int)get_local_id(0);
    scratch[lid] = mine;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int stride = (int)get_local_size(0) / 2; stride > 0; stride /= 2) {
        if (lid < stride) {
            for (int k = 0; k < 6; ++k) {
                scratch[lid].lo[k] = fmin(scratch[lid].lo[k], scratch[lid + stride].lo[k]);
                scratch[lid].hi[k] = fmax(scratch[lid].hi[k], scratch[lid + stride].hi[k]);
            }
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
}

/* The group's share is a contiguous slice of [0, n): group g takes
 * [g * per_group, (g + 1) * per_group). indices[i] = i starts the builder's index array.
 * first_bad holds the lowest index of a triangle with
 * a NaN/Inf vertex (atomic_min: order-independent), n when all are finite. */
REEL_INLINE void prim_bounds_group(__global const Triangle* triangles, const int n,
                                   const int per_group, __global Aabb* boxes, __global int* indices,
                                   __global Bounds6* partials, __global int* first_bad,
                                   __local Bounds6* scratch) {
    const int begin = min(n, (int)get_group_id(0) * per_group);
    const int end = min(n, begin + per_group);
    /* float4 unions while looping (one min/max instruction per side); Bounds6 for the
     * reduction. A non-finite triangle's box is garbage, but the build stops on it. */
    Aabb box_acc = aabb_empty(), centroid_acc = aabb_empty();
    int bad = n;
    GROUP_LOOP_BEGIN(i, begin, end)
        const Triangle t = triangles[i];
        if (!triangle_is_finite(t)) bad = min(bad, i);
        const Aabb box = triangle_bounds(t);
        boxes[i] = box;
        indices[i] = i;
        box_acc = aabb_union(box_acc, box);
        centroid_acc = aabb_grow_point(centroid_acc, aabb_centroid(box));
    GROUP_LOOP_END
    Bounds6 mine; /* box lo xyz then centroid lo xyz, the same for hi */
    vstore3(box_acc.lo.xyz, 0, mine.lo);
    vstore3(centroid_acc.lo.xyz, 1, mine.lo);
    vstore3(box_acc.hi.xyz, 0, mine.hi);
    vstore3(centroid_acc.hi.xyz, 1, mine.hi);
    if (bad < n) atomic_min(first_bad, bad);
    bounds6_reduce_group(scratch, mine);
    if (get_local_id(0) == 0) partials[get_group_id(0)] = scratch[0];
}

/* One group: folds `count` partials into the root box and centroid bounds. */
REEL_INLINE void reduce_bounds_group(__global const Bounds6* partials, const int count,
                                     __global Aabb* root_box, __global Aabb* root_centroids,
                                     __local Bounds6* scratch) {
    Bounds6 mine;
    bounds6_empty(&mine);
    for (int p = (int)get_local_id(0); p < count; p += (int)get_local_size(0)) {
        for (int k = 0; k < 6; ++k) {
            mine.lo[k] = fmin(mine.lo[k], partials[p].lo[k]);
            mine.hi[k] = fmax(mine.hi[k], partials[p].hi[k]);
        }
    }
    bounds6_reduce_group(scratch, mine);
    if (get_local_id(0) == 0) {
        const Bounds6 r = scratch[0];
        root_box->lo = (float4)(r.lo[0], r.lo[1], r.lo[2], 0.0f);
        root_box->hi = (float4)(r.hi[0], r.hi[1], r.hi[2], 0.0f);
        root_centroids->lo = (float4)(r.lo[3], r.lo[4], r.lo[5], 0.0f);
        root_centroids->hi = (float4)(r.hi[3], r.hi[4], r.hi[5], 0.0f);
    }
}

#endif
