/* Morton codes of the triangles' centroids over the root's centroid bounds, 10 bits an axis
 * interleaved as ...zyxzyx, so that sorting by code orders the triangles along a Z-curve. */
#ifndef REEL_KERNEL_LBVH_MORTON_H
#define REEL_KERNEL_LBVH_MORTON_H

#include "../../shared/aabb.h"
#include "../../shared/lbvh_types.h"
#include "item_range.h"

#define REEL_MORTON_CELLS 1024 /* per axis: 2^(REEL_LBVH_CODE_BITS / 3) */

/* The low 10 bits of v, moved to every third bit. */
REEL_INLINE u32 morton_spread(u32 v) {
    v &= 0x3FFu;
    v = (v | (v << 16)) & 0x030000FFu;
    v = (v | (v << 8)) & 0x0300F00Fu;
    v = (v | (v << 4)) & 0x030C30C3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
}

/* Cells per unit length along each axis; 0 along an axis without extent. */
REEL_INLINE f32x4 morton_scale(Aabb centroids) {
    const f32x4 extent = centroids.hi - centroids.lo;
    const f32x4 scale = (f32x4)((float)REEL_MORTON_CELLS) / extent;
    return select((f32x4)(0.0f), scale, extent > (f32x4)(0.0f));
}

/* The clamp also catches the inf and NaN that a non-finite triangle (the build reports it and
 * keeps nothing) or a huge scale gives: fmax(NaN, 0) is 0. */
REEL_INLINE u32 morton_code(f32x4 centroid, Aabb centroids, f32x4 scale) {
    const f32x4 cell = fmin(fmax((centroid - centroids.lo) * scale, (f32x4)(0.0f)),
                            (f32x4)((float)(REEL_MORTON_CELLS - 1)));
    return (morton_spread((u32)cell.z) << 2) | (morton_spread((u32)cell.y) << 1) |
           morton_spread((u32)cell.x);
}

/* pairs[i]: triangle i's code in the high half, i in the low. */
REEL_INLINE void morton_codes_item(const i32 n, __global const Aabb* boxes,
                                   __global const Aabb* root_centroids, __global ulong* pairs) {
    const Aabb centroids = *root_centroids;
    const f32x4 scale = morton_scale(centroids);
    const ItemRange r = item_range(0, n);
    for (i32 i = r.begin; i < r.end; ++i)
        pairs[i] = ((ulong)morton_code(aabb_centroid(boxes[i]), centroids, scale) << 32) | (u32)i;
}

#endif
