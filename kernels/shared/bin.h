#ifndef REEL_SHARED_BIN_H
#define REEL_SHARED_BIN_H
/* One SAH bin: how many triangles fell into it, the union of their boxes (for the split
 * cost and the child boxes) and the union of their centroids (the child's centroid bounds,
 * which the next level bins over). Min/max are exact, so merging in any order gives the
 * same bits: the basis of the builder's determinism. */

#include "primitive.h"

typedef struct Bin {
    Aabb box;
    Aabb centroids;
    i32 count;
    i32 pad0, pad1, pad2;
} Bin;

/* The partial result of one work-group (or one host pass): bins for 3 axes and the range
 * of triangle ids seen, which the index-median fallback splits. */
typedef struct BinHeader {
    i32 id_lo, id_hi;
    i32 pad0, pad1;
} BinHeader;

REEL_STATIC_ASSERT(sizeof(Bin) == 80, bin_is_80_bytes);

REEL_INLINE Aabb aabb_empty(void) {
    Aabb b;
    b.lo.x = b.lo.y = b.lo.z = INFINITY;
    b.hi.x = b.hi.y = b.hi.z = -INFINITY;
    b.lo.w = b.hi.w = 0.0f;
    return b;
}

/* Unions are the builder's inner loop. On the device they are float4 min/max (one
 * instruction per side); the host does the same per component. With NaN rejected up front
 * and zeros canonical, both give the same bits. */
#ifdef __OPENCL_VERSION__
REEL_INLINE Aabb aabb_union(Aabb a, Aabb b) {
    Aabb r;
    r.lo = fmin(a.lo, b.lo);
    r.hi = fmax(a.hi, b.hi);
    return r;
}

REEL_INLINE Aabb aabb_grow_point(Aabb a, f32x4 p) {
    Aabb r;
    r.lo = fmin(a.lo, p);
    r.hi = fmax(a.hi, p);
    return r;
}
#else
REEL_INLINE Aabb aabb_union(Aabb a, Aabb b) {
    Aabb r;
    r.lo = {fmin(a.lo.x, b.lo.x), fmin(a.lo.y, b.lo.y), fmin(a.lo.z, b.lo.z), 0.0f};
    r.hi = {fmax(a.hi.x, b.hi.x), fmax(a.hi.y, b.hi.y), fmax(a.hi.z, b.hi.z), 0.0f};
    return r;
}

REEL_INLINE Aabb aabb_grow_point(Aabb a, f32x4 p) {
    Aabb r;
    r.lo = {fmin(a.lo.x, p.x), fmin(a.lo.y, p.y), fmin(a.lo.z, p.z), 0.0f};
    r.hi = {fmax(a.hi.x, p.x), fmax(a.hi.y, p.y), fmax(a.hi.z, p.z), 0.0f};
    return r;
}
#endif

REEL_INLINE Bin bin_empty(void) {
    Bin b;
    b.box = aabb_empty();
    b.centroids = aabb_empty();
    b.count = 0;
    b.pad0 = b.pad1 = b.pad2 = 0;
    return b;
}

REEL_INLINE Bin bin_merge(Bin a, Bin b) {
    Bin r;
    r.box = aabb_union(a.box, b.box);
    r.centroids = aabb_union(a.centroids, b.centroids);
    r.count = a.count + b.count;
    r.pad0 = r.pad1 = r.pad2 = 0;
    return r;
}

REEL_INLINE float f32x4_axis(f32x4 v, i32 axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

#endif
