#ifndef REEL_SHARED_BIN_H
#define REEL_SHARED_BIN_H
/* One SAH bin: how many triangles fell into it and the union of their boxes (for the split
 * cost and the child boxes). Min/max are exact, so merging in any order gives the same bits:
 * the basis of the builder's determinism. The children's centroid bounds, which the next
 * level bins over, are not kept per bin (that would double every bin update): whoever moves
 * the triangles to their side gathers them (kernels/build/partition.h, subtree.h, the
 * binned-cpu builder), an exact min/max over the same centroids. */

#include "aabb.h"

/* The address space of a node's bins: local memory in every kernel that bins. */
#ifdef REEL_OPENCL_C
#define REEL_BINS_SPACE __local
#else
#define REEL_BINS_SPACE
#endif

typedef struct Bin {
    Aabb box;
    i32 count;
    i32 pad0, pad1, pad2;
} Bin;

/* The range of triangle ids a node's binning saw, which the index-median fallback splits
 * (choose_split, sah.h). It travels beside a node's bins: the partial bins of one work-group
 * (or one host pass) have one. */
typedef struct IdRange {
    i32 id_lo, id_hi;
    i32 pad0, pad1;
} IdRange;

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

/* The range of no ids: id_range_merge() with it, or id_range_add() to it, gives the other. */
REEL_INLINE IdRange id_range_empty(void) {
    IdRange r;
    r.id_lo = 0x7FFFFFFF; /* INT_MAX, which the host's <climits> and OpenCL C both spell */
    r.id_hi = -0x7FFFFFFF - 1;
    r.pad0 = r.pad1 = 0;
    return r;
}

REEL_INLINE IdRange id_range_add(IdRange r, i32 id) {
    r.id_lo = id < r.id_lo ? id : r.id_lo;
    r.id_hi = id > r.id_hi ? id : r.id_hi;
    return r;
}

REEL_INLINE IdRange id_range_merge(IdRange a, IdRange b) {
    IdRange r;
    r.id_lo = a.id_lo < b.id_lo ? a.id_lo : b.id_lo;
    r.id_hi = a.id_hi > b.id_hi ? a.id_hi : b.id_hi;
    r.pad0 = r.pad1 = 0;
    return r;
}

/* A bin's slot among a node's 3 * nb bins, axis-major: bin b of axis `axis`. */
REEL_INLINE i32 bin_slot(i32 axis, i32 b, i32 nb) { return axis * nb + b; }

/* One triangle's box into its bin. */
REEL_INLINE void bin_add_box(REEL_BINS_SPACE Bin* bin, Aabb box) {
    bin->box = aabb_union(bin->box, box);
    bin->count += 1;
}

REEL_INLINE float f32x4_axis(f32x4 v, i32 axis) {
    return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

#endif
