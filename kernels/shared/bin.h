#ifndef REEL_SHARED_BIN_H
#define REEL_SHARED_BIN_H
/* One SAH bin: how many triangles fell into it and the union of their boxes (for the split
 * cost and the child boxes). Min/max are exact, so merging in any order gives the same bits:
 * the basis of the builder's determinism. The children's centroid bounds, which the next
 * level bins over, are not kept per bin (that would double every bin update): whoever moves
 * the triangles to their side gathers them (kernels/build/partition.cl, subtree.h, the
 * binned-cpu builder), an exact min/max over the same centroids. */

#include "aabb.h"

typedef struct Bin {
    Aabb box;
    i32 count;
    i32 pad0, pad1, pad2;
} Bin;

/* The partial result of one work-group (or one host pass): bins for 3 axes and the range
 * of triangle ids seen, which the index-median fallback splits. */
typedef struct BinHeader {
    i32 id_lo, id_hi;
    i32 pad0, pad1;
} BinHeader;

REEL_STATIC_ASSERT(sizeof(Bin) == 48, bin_is_48_bytes);

REEL_INLINE Bin bin_empty(void) {
    Bin b;
    b.box = aabb_empty();
    b.count = 0;
    b.pad0 = b.pad1 = b.pad2 = 0;
    return b;
}

REEL_INLINE Bin bin_merge(Bin a, Bin b) {
    Bin r;
    r.box = aabb_union(a.box, b.box);
    r.count = a.count + b.count;
    r.pad0 = r.pad1 = r.pad2 = 0;
    return r;
}

REEL_INLINE float f32x4_axis(f32x4 v, i32 axis) {
    return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

#endif
