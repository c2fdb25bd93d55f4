/* Binning of one work-group's share of a node (Sopin et al.: "bins in local memory, merged
 * by a parallel reduction"). The pattern is the one PoCL likes: each work-item accumulates
 * its own row of bins over a contiguous share (no atomics: per-triangle local atomics are
 * 15-20x slower there, POCL_NOTES.md), then the group folds the rows, each work-item owning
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

typedef struct {
    float lo[3];
    float scale[3];
} BinMapping3;

inline BinMapping3 bin_mapping_for(Aabb centroids, int nb) {
    BinMapping3 m;
    m.lo[0] = centroids.lo.x;
    m.lo[1] = centroids.lo.y;
    m.lo[2] = centroids.lo.z;
    m.scale[0] = bin_scale(centroids.lo.x, centroids.hi.x, nb);
    m.scale[1] = bin_scale(centroids.lo.y, centroids.hi.y, nb);
    m.scale[2] = bin_scale(centroids.lo.z, centroids.hi.z, nb);
    return m;
}

inline void bin_add(__local Bin* bin, Aabb box, f32x4 c) {
    bin->box = aabb_union(bin->box, box);
    bin->centroids = aabb_grow_point(bin->centroids, c);
    bin->count += 1;
}

/* Bins indices[begin, end) (this group's share) into 3 * nb bins and leaves the group's
 * merged bins in scratch[0 .. 3 * nb) and the id range in ids[0]. scratch holds
 * wg * REEL_BINS3 bins:
 * row w is work-item w's own bins (local memory is plain RAM on CPU devices, so this costs
 * what private bins would, without the copy). */
inline void bin_group_share(__global const Aabb* boxes, __global const int* indices, int begin,
                            int end, int nb, __local Bin* scratch, __local BinHeader* ids,
                            BinMapping3 m) {
    const int lid = (int)get_local_id(0);
    const int wg = (int)get_local_size(0);
    const int nb3 = 3 * nb;
    __local Bin* mine = scratch + lid * nb3;
    for (int j = 0; j < nb3; ++j) mine[j] = bin_empty();
    BinHeader id_range;
    id_range.id_lo = INT_MAX;
    id_range.id_hi = INT_MIN;
    id_range.pad0 = id_range.pad1 = 0;
    GROUP_LOOP_BEGIN(i, begin, end)
        const int id = indices[i];
        const Aabb box = boxes[id];
        const f32x4 c = aabb_centroid(box);
        bin_add(&mine[bin_index(c.x, m.lo[0], m.scale[0], nb)], box, c);
        bin_add(&mine[nb + bin_index(c.y, m.lo[1], m.scale[1], nb)], box, c);
        bin_add(&mine[2 * nb + bin_index(c.z, m.lo[2], m.scale[2], nb)], box, c);
        id_range.id_lo = min(id_range.id_lo, id);
        id_range.id_hi = max(id_range.id_hi, id);
    GROUP_LOOP_END
    ids[lid] = id_range;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (wg > 1) {
        for (int j = lid; j < nb3; j += wg) {
            Bin acc = scratch[j];
            for (int w = 1; w < wg; ++w) acc = bin_merge(acc, scratch[w * nb3 + j]);
            scratch[j] = acc;
        }
        if (lid == 0) {
            BinHeader acc = ids[0];
            for (int w = 1; w < wg; ++w) {
                acc.id_lo = min(acc.id_lo, ids[w].id_lo);
                acc.id_hi = max(acc.id_hi, ids[w].id_hi);
            }
            ids[0] = acc;
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
}

inline BinHeader bin_header_merge(BinHeader a, BinHeader b) {
    BinHeader r;
    r.id_lo = min(a.id_lo, b.id_lo);
    r.id_hi = max(a.id_hi, b.id_hi);
    r.pad0 = r.pad1 = 0;
    return r;
}

#endif
