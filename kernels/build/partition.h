/* partition_large / partition_medium: the scatter of triangle indices into the next
 * level's buffer (Sopin et al.: a radix-sort-like scatter without a global prefix sum).
 * Each work-group counts its slice's left and right triangles, reserves its output ranges
 * with one global atomic per side on the node's cursors (left grows up from the node's
 * start, right grows down from its end), then scatters.
 *
 * Why this stays deterministic although the reservation order is not: it only permutes
 * triangles *within* a child's range. Everything later is order-independent: bins are
 * exact min/max/count merges, the index-median fallback splits by id value, and the final
 * leaf pass sorts each leaf's indices. */
#ifndef REEL_KERNEL_PARTITION_H
#define REEL_KERNEL_PARTITION_H

#include "../shared/aabb.h"
#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "binning.h"
#include "child_centroids.h"
#include "group_loop.h"
#include "group_scan.h"
#include "level_share.h"

/* A partitioning group's local memory: each work-item's side counts (the scan's buffer), the
 * group's reserved output bases, and each work-item's two children's centroid bounds. */
typedef struct PartitionLocals {
    int2 side_counts[REEL_WG_LM];
    int bases[2];
    Aabb centroids[2 * REEL_WG_LM];
} PartitionLocals;

/* Whether the triangle at index position i, id `id`, goes left: from the bins the binning
 * pass kept per triangle (bin_of; goes_left() of kernels/shared/sah.h recomputes the same
 * bin from the centroid, without the gather), or from the id for an index-median split: no
 * box is read again to decide. */
REEL_INLINE int goes_left_at(SplitDecision d, __global const uchar4* bin_of, int i, int id) {
    if (d.mode == REEL_SPLIT_INDEX) return id <= d.position;
    const uchar4 b = bin_of[i];
    return (d.axis == 0 ? b.x : (d.axis == 1 ? b.y : b.z)) < d.position;
}

/* This work-item's left and right counts over its share of indices[begin, end). For an SAH
 * split they are the binning's own counts of this work-item's share (bin_group_share takes
 * the same shares): the bins below the split position and the rest. Otherwise (an index
 * split, or a GPU group's single shared bin row) the share is classified once more. */
REEL_INLINE int2 count_sides(SplitDecision d, __global const uchar4* bin_of,
                             __global const int* indices, int begin, int end,
                             __global const int* my_counts, int nb) {
#ifndef REEL_BIN_SHARED_ATOMICS
    if (d.mode == REEL_SPLIT_SAH) {
        int nl = 0, n = 0;
        for (int b = 0; b < nb; ++b) {
            const int c = my_counts[d.axis * nb + b];
            n += c;
            nl += b < d.position ? c : 0;
        }
        return (int2)(nl, n - nl);
    }
#endif
    int nl = 0, nr = 0;
    GROUP_LOOP_BEGIN(i, begin, end)
        const int left = goes_left_at(d, bin_of, i, indices[i]);
        nl += left;
        nr += 1 - left;
    GROUP_LOOP_END
    return (int2)(nl, nr);
}

/* Writes this work-item's share: left ids and their boxes from out_l up, right ones from out_r
 * up. The boxes move with the ids, so that every pass of the next level reads them in order:
 * two sequential output streams per work-item instead of a gather by id per triangle. Each
 * box passes through here once, so the children's centroid bounds are gathered on the way
 * (centroids[0] left, [1] right), where bins would have to grow them three times per
 * triangle. */
REEL_INLINE void scatter_sides(SplitDecision d, __global const uchar4* bin_of,
                               __global const int* indices_in, __global const Aabb* boxes_in,
                               int begin, int end, __global int* indices_out,
                               __global Aabb* boxes_out, int out_l, int out_r,
                               __local Aabb* centroids) {
    Aabb lc = aabb_empty(), rc = aabb_empty();
    GROUP_LOOP_BEGIN(i, begin, end)
        const int id = indices_in[i];
        const Aabb box = boxes_in[i];
        const f32x4 c = aabb_centroid(box);
        int dst;
        if (goes_left_at(d, bin_of, i, id)) {
            dst = out_l++;
            lc = aabb_grow_point(lc, c);
        } else {
            dst = out_r++;
            rc = aabb_grow_point(rc, c);
        }
        indices_out[dst] = id;
        boxes_out[dst] = box;
    GROUP_LOOP_END
    centroids[0] = lc;
    centroids[1] = rc;
}

#ifdef REEL_STRIDED_LOOPS
/* GPUs: the group's share row by row, one triangle per work-item; a scan of the row's sides
 * gives each triangle the next free slot of its side after the row's triangles of that side
 * before it, so neighbouring work-items write neighbouring slots (coalesced), where
 * per-work-item cursors would send a warp's stores to 32 places. The group's sides start at
 * out_l and out_r (its reservation). */
REEL_INLINE void scatter_rows(SplitDecision d, __global const uchar4* bin_of,
                              __global const int* indices_in, __global const Aabb* boxes_in,
                              int begin, int end, __global int* indices_out,
                              __global Aabb* boxes_out, int out_l, int out_r, __local int2* buf,
                              __local Aabb* centroids) {
    const int lid = (int)get_local_id(0), wg = (int)get_local_size(0);
    Aabb lc = aabb_empty(), rc = aabb_empty();
    for (int row = begin; row < end; row += wg) { /* the same trip count for the whole group */
        const int i = row + lid, valid = i < end;
        const int id = valid ? indices_in[i] : 0;
        const int left = valid && goes_left_at(d, bin_of, i, id);
        const Int2Scan s = group_scan_int2(buf, valid ? (int2)(left, 1 - left) : (int2)(0));
        if (valid) {
            const Aabb box = boxes_in[i];
            const f32x4 c = aabb_centroid(box);
            const int dst = left ? out_l + s.before.x : out_r + s.before.y;
            indices_out[dst] = id;
            boxes_out[dst] = box;
            if (left)
                lc = aabb_grow_point(lc, c);
            else
                rc = aabb_grow_point(rc, c);
        }
        out_l += s.total.x;
        out_r += s.total.y;
    }
    centroids[0] = lc;
    centroids[1] = rc;
}
#endif

REEL_INLINE void partition_share(const int g, __global const GroupMap* groups,
                                 __global const StageTask* stage_tasks,
                                 __global const BuildTask* tasks,
                                 __global const SplitDecision* decisions,
                                 __global const uchar4* bin_of, __global const int* indices_in,
                                 __global int* indices_out, __global const Aabb* boxes_in,
                                 __global Aabb* boxes_out, __global const int* wi_counts,
                                 __global int* cursors, __global ChildCentroids* child_centroids,
                                 __local PartitionLocals* locals, const BuildParams params) {
    const GroupMap gm = groups[g];
    const StageTask st = stage_tasks[gm.stage_task];
    const int task = st.task;
    const SplitDecision d = decisions[task];
    if (d.mode == REEL_SPLIT_LEAF) return; /* uniform per group: no barrier is skipped unevenly */
    const int lid = (int)get_local_id(0), wg = (int)get_local_size(0);

    const int nb = bins_for_count(tasks[task].count, params);
    __local int* bases = locals->bases;
    __local Aabb* centroids = locals->centroids;
    /* The group's left and right counts: each work-item's (before) and the group's (total). */
    const Int2Scan sides =
        group_scan_int2(locals->side_counts, count_sides(d, bin_of, indices_in, gm.begin, gm.end,
                                                         wi_counts + work_item_counts_at(g), nb));
    if (lid == 0) { /* the reservation: the only global atomics of the partition */
        const int sl = sides.total.x, sr = sides.total.y;
        bases[0] = sl ? atomic_add(&cursors[2 * task], sl) : 0;
        bases[1] = sr ? atomic_sub(&cursors[2 * task + 1], sr) - sr : 0;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    /* Each work-item's centroid bounds go straight to local memory: a private array whose
     * address is taken and that lives across the barrier below came back wrong on PoCL
     * (kernels/NOTES.md). */
#ifdef REEL_STRIDED_LOOPS
    scatter_rows(d, bin_of, indices_in, boxes_in, gm.begin, gm.end, indices_out, boxes_out,
                 bases[0], bases[1], locals->side_counts, centroids + 2 * lid);
#else
    scatter_sides(d, bin_of, indices_in, boxes_in, gm.begin, gm.end, indices_out, boxes_out,
                  bases[0] + sides.before.x, bases[1] + sides.before.y, centroids + 2 * lid);
#endif
    if (d.mode != REEL_SPLIT_SAH) return; /* an index split's children keep the node's bounds */
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        Aabb sides_of_group[2] = {centroids[0], centroids[1]};
        for (int w = 1; w < wg; ++w) {
            sides_of_group[0] = aabb_union(sides_of_group[0], centroids[2 * w]);
            sides_of_group[1] = aabb_union(sides_of_group[1], centroids[2 * w + 1]);
        }
        child_centroids_merge(&child_centroids[task], sides_of_group, st.groups > 1);
    }
}

/* One work-group of partition_large / partition_medium: its slice of the level's group map. */
REEL_INLINE void partition_group(
    __global const LevelCounters* level, __global const GroupMap* groups,
    __global const StageTask* stage_tasks, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const uchar4* bin_of,
    __global const int* indices_in, __global int* indices_out, __global const Aabb* boxes_in,
    __global Aabb* boxes_out, __global const int* wi_counts, __global int* cursors,
    __global ChildCentroids* child_centroids, const BuildParams params,
    __local PartitionLocals* locals, const int medium) {
    const int item = spread_group(stage_groups(level, medium)); /* level_share.h */
    if (item < 0) return;
    const int g = stage_first_group(level, medium) + item;
    /* a node of one group: partitioned by its binning group (bin_pass.h) */
    if (sole_group_finishes(stage_tasks[groups[g].stage_task], medium)) return;
    partition_share(g, groups, stage_tasks, tasks, decisions, bin_of, indices_in, indices_out,
                    boxes_in, boxes_out, wi_counts, cursors, child_centroids, locals, params);
}

#endif
