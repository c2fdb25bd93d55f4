/* Binning of one work-group's share of a node (Sopin et al.: "bins in local memory, merged
 * by a parallel reduction"). The pattern is the one PoCL likes: each work-item accumulates
 * its own row of bins over a contiguous share (no atomics: per-triangle local atomics are
 * far slower there, kernels/NOTES.md), then the group folds the rows, each work-item owning
 * some bins and merging all rows of them: a fixed number of iterations (the group size),
 * independent of the data. */
#ifndef REEL_KERNEL_BINNING_H
#define REEL_KERNEL_BINNING_H

#include "../shared/aabb.h"
#include "../shared/bin.h"
#include "../shared/bin_mapping.h"
#include "group_loop.h"

/* REEL_BINS_MAX: the larger of bins and top_bins, which sizes every bin array; a node uses
 * nb = bins_for_count() of them per axis, 3 * nb in all, axis-major. */
#ifndef REEL_BINS_MAX
#define REEL_BINS_MAX 64
#endif
#define REEL_BINS3 (3 * REEL_BINS_MAX)

/* Rows of bins a binning group keeps in local memory: one per work-item, or one shared by
 * the whole group with REEL_BIN_SHARED_ATOMICS. */
#ifdef REEL_BIN_SHARED_ATOMICS
#define REEL_BIN_ROWS(wg) 1
#else
#define REEL_BIN_ROWS(wg) (wg)
#endif

/* The id range of indices[begin, end) (this work-item's part of it), for an id split. */
REEL_INLINE IdRange id_range_of_share(__global const int* indices, int begin, int end) {
    IdRange r = id_range_empty();
    GROUP_LOOP_BEGIN(i, begin, end)
        r = id_range_add(r, indices[i]);
    GROUP_LOOP_END
    return r;
}

/* Floats mapped to ints whose order matches theirs (negative values get their magnitude bits
 * flipped), so that integer atomic_min/atomic_max give exactly the bits a sequential fmin/fmax
 * would. OpenCL 1.2 has no float atomics. */
REEL_INLINE int float_order_key(float f) {
    const int i = as_int(f);
    return i >= 0 ? i : i ^ 0x7FFFFFFF;
}

REEL_INLINE float float_from_order_key(int k) { return as_float(k >= 0 ? k : k ^ 0x7FFFFFFF); }

/* The bins of the triangle with box `box` on the three axes, kept in bin_of[i] so that the
 * partition knows each side without gathering the box again. */
REEL_INLINE int4 bin_triangle(Aabb box, BinMapping m, int nb, __global uchar4* bin_of, int i) {
    const int4 b = bin_index4(aabb_centroid(box), m.lo, m.scale, nb); /* w: 0 */
    bin_of[i] = convert_uchar4(b);
    return b;
}

/* Where work-item get_local_id(0) of binning group g keeps its own bin counts, in rows of
 * REEL_BINS3 (none with REEL_BIN_SHARED_ATOMICS: the group has a single row). */
REEL_INLINE int work_item_counts_at(int g) {
#ifdef REEL_BIN_SHARED_ATOMICS
    return 0 * g;
#else
    return (g * (int)get_local_size(0) + (int)get_local_id(0)) * REEL_BINS3;
#endif
}

#ifndef REEL_BIN_SHARED_ATOMICS
/* Bins indices[begin, end) (this group's share; boxes[i] is the box of triangle indices[i])
 * into 3 * nb bins and leaves the group's
 * merged bins in scratch[0 .. 3 * nb) and the id range in ids[0]. scratch holds
 * wg * 3 * nb bins: row w is work-item w's own bins (local memory is plain RAM on CPU
 * devices, so this costs what private bins would, without the copy). The work-item's own
 * counts go to my_counts[0 .. 3 * nb): the partition, whose work-items take the same shares,
 * reads its side counts there instead of classifying every triangle once more. */
REEL_INLINE void bin_share_in_rows(__global const Aabb* boxes, __global const int* indices,
                                   int begin, int end, int nb, __local Bin* scratch,
                                   __local IdRange* ids, BinMapping m, __global uchar4* bin_of,
                                   __global int* my_counts) {
    const int lid = (int)get_local_id(0);
    const int wg = (int)get_local_size(0);
    const int nb3 = 3 * nb;
    __local Bin* mine = scratch + lid * nb3;
    for (int j = 0; j < nb3; ++j) mine[j] = bin_empty();
    GROUP_LOOP_BEGIN(i, begin, end)
        const Aabb box = boxes[i]; /* boxes travel with their ids: read in order */
        const int4 b = bin_triangle(box, m, nb, bin_of, i);
        bin_add_box(&mine[bin_slot(0, b.x, nb)], box);
        bin_add_box(&mine[bin_slot(1, b.y, nb)], box);
        bin_add_box(&mine[bin_slot(2, b.z, nb)], box);
    GROUP_LOOP_END
    for (int j = 0; j < nb3; ++j) my_counts[j] = mine[j].count;
    /* the id range only where an id split can follow; an empty share otherwise */
    ids[lid] = id_range_of_share(indices, begin, bin_mapping_needs_ids(m) ? end : begin);
    barrier(CLK_LOCAL_MEM_FENCE);
    if (wg > 1) {
        for (int j = lid; j < nb3; j += wg) {
            Bin acc = scratch[j];
            for (int w = 1; w < wg; ++w) acc = bin_merge(acc, scratch[w * nb3 + j]);
            scratch[j] = acc;
        }
        if (lid == 0) {
            IdRange acc = ids[0];
            for (int w = 1; w < wg; ++w) acc = id_range_merge(acc, ids[w]);
            ids[0] = acc;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
}

#else
/* REEL_BIN_SHARED_ATOMICS, for GPUs: one set of 3 * nb bins per group in local memory,
 * updated with local integer atomics on order keys (fast on GPUs, 15-20x slow on PoCL): the
 * result equals the per-work-item variant's, bit for bit. Local memory no longer grows with
 * the group size, which is what lets a GPU run the paper's wide groups. */
/* A Bin seen as ints (kernels/shared/bin.h): box lo xyzw at 0-3, box hi xyzw at 4-7, the
 * count at 8, padding to 12. The box lanes but w hold order keys while the group bins. */
#define REEL_BIN_INTS 12
#define REEL_BIN_INT_LO 0
#define REEL_BIN_INT_HI 4
#define REEL_BIN_INT_COUNT 8

REEL_INLINE int bin_int_is_box_key(int field) {
    return field < REEL_BIN_INT_COUNT && field % 4 != 3;
}

REEL_INLINE void bin_add_atomic(__local int* bin, Aabb box) {
    atomic_min(&bin[REEL_BIN_INT_LO + 0], float_order_key(box.lo.x));
    atomic_min(&bin[REEL_BIN_INT_LO + 1], float_order_key(box.lo.y));
    atomic_min(&bin[REEL_BIN_INT_LO + 2], float_order_key(box.lo.z));
    atomic_max(&bin[REEL_BIN_INT_HI + 0], float_order_key(box.hi.x));
    atomic_max(&bin[REEL_BIN_INT_HI + 1], float_order_key(box.hi.y));
    atomic_max(&bin[REEL_BIN_INT_HI + 2], float_order_key(box.hi.z));
    atomic_inc(&bin[REEL_BIN_INT_COUNT]);
}

/* No per-work-item rows, so no per-work-item counts: the partition counts its sides. */
REEL_INLINE void bin_share_in_one_row(__global const Aabb* boxes, __global const int* indices,
                                      int begin, int end, int nb, __local Bin* scratch,
                                      __local IdRange* ids, BinMapping m, __global uchar4* bin_of) {
    const int lid = (int)get_local_id(0);
    const int wg = (int)get_local_size(0);
    const int nb3 = 3 * nb;
    __local int* bins = (__local int*)scratch;
    const int lo_key = float_order_key(INFINITY), hi_key = float_order_key(-INFINITY);
    for (int j = lid; j < nb3 * REEL_BIN_INTS; j += wg) {
        const int field = j % REEL_BIN_INTS;
        bins[j] = bin_int_is_box_key(field) ? (field >= REEL_BIN_INT_HI ? hi_key : lo_key) : 0;
    }
    __local int* id_range = (__local int*)ids;
    if (lid == 0) ids[0] = id_range_empty();
    barrier(CLK_LOCAL_MEM_FENCE);
    GROUP_LOOP_BEGIN(i, begin, end)
        const Aabb box = boxes[i]; /* boxes travel with their ids: read in order */
        const int4 b = bin_triangle(box, m, nb, bin_of, i);
        bin_add_atomic(&bins[bin_slot(0, b.x, nb) * REEL_BIN_INTS], box);
        bin_add_atomic(&bins[bin_slot(1, b.y, nb) * REEL_BIN_INTS], box);
        bin_add_atomic(&bins[bin_slot(2, b.z, nb) * REEL_BIN_INTS], box);
    GROUP_LOOP_END
    if (bin_mapping_needs_ids(m)) {
        const IdRange mine = id_range_of_share(indices, begin, end);
        atomic_min(&id_range[0], mine.id_lo);
        atomic_max(&id_range[1], mine.id_hi);
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int j = lid; j < nb3 * REEL_BIN_INTS; j += wg) {
        const int field = j % REEL_BIN_INTS;
        if (bin_int_is_box_key(field)) bins[j] = as_int(float_from_order_key(bins[j]));
    }
    barrier(CLK_LOCAL_MEM_FENCE);
}
#endif

/* Bins this group's share of a node, indices[begin, end), into scratch[0 .. 3 * nb) and the
 * id range into ids[0], and this work-item's own counts into my_counts (rows only). */
REEL_INLINE void bin_group_share(__global const Aabb* boxes, __global const int* indices, int begin,
                                 int end, int nb, __local Bin* scratch, __local IdRange* ids,
                                 BinMapping m, __global uchar4* bin_of, __global int* my_counts) {
#ifdef REEL_BIN_SHARED_ATOMICS
    bin_share_in_one_row(boxes, indices, begin, end, nb, scratch, ids, m, bin_of);
#else
    bin_share_in_rows(boxes, indices, begin, end, nb, scratch, ids, m, bin_of, my_counts);
#endif
}

#endif
