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

/* This work-item's left and right counts over its share of indices[begin, end). */
REEL_INLINE int2 count_sides(SplitDecision d, float lo, float scale, int nb,
                        __global const Aabb* boxes, __global const int* indices, int begin,
                        int end) {
    int nl = 0, nr = 0;
    GROUP_LOOP_BEGIN(i, begin, end)
        const int id = indices[i];
        if (goes_left(d, aabb_centroid(boxes[id]), id, lo, scale, nb)) ++nl; else ++nr;
    GROUP_LOOP_END
    return (int2)(nl, nr);
}

/* Writes this work-item's share: left ids from out_l up, right ids from out_r up. */
REEL_INLINE void scatter_sides(SplitDecision d, float lo, float scale, int nb,
                          __global const Aabb* boxes, __global const int* indices_in, int begin,
                          int end, __global int* indices_out, int out_l, int out_r) {
    GROUP_LOOP_BEGIN(i, begin, end)
        const int id = indices_in[i];
        if (goes_left(d, aabb_centroid(boxes[id]), id, lo, scale, nb))
            indices_out[out_l++] = id;
        else
            indices_out[out_r++] = id;
    GROUP_LOOP_END
}

REEL_INLINE void partition_share(const int g, __global const GroupMap* groups,
                            __global const StageTask* stage_tasks, __global const BuildTask* tasks,
                            __global const SplitDecision* decisions, __global const Aabb* boxes,
                            __global const int* indices_in, __global int* indices_out,
                            __global int* cursors, __local int* left_counts,
                            __local int* right_counts, __local int* bases,
                            const BuildParams params) {
    const GroupMap gm = groups[g];
    const int task = stage_tasks[gm.stage_task].task;
    const SplitDecision d = decisions[task];
    if (d.mode == REEL_SPLIT_LEAF) return; /* uniform per group: no barrier is skipped unevenly */
    const int nb = bins_for_count(tasks[task].count, params);
    const BinMapping3 m = bin_mapping_for(tasks[task].centroids, nb);
    const float lo = m.lo[d.axis], scale = m.scale[d.axis];
    const int lid = (int)get_local_id(0), wg = (int)get_local_size(0);

    const int2 sides = count_sides(d, lo, scale, nb, boxes, indices_in, gm.begin, gm.end);
    left_counts[lid] = sides.x;
    right_counts[lid] = sides.y;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        int sl = 0, sr = 0;
        for (int w = 0; w < wg; ++w) {
            const int l = left_counts[w], r = right_counts[w];
            left_counts[w] = sl;
            right_counts[w] = sr;
            sl += l;
            sr += r;
        }
        /* The reservation: the only global atomics of the partition. */
        bases[0] = sl ? atomic_add(&cursors[2 * task], sl) : 0;
        bases[1] = sr ? atomic_sub(&cursors[2 * task + 1], sr) - sr : 0;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    scatter_sides(d, lo, scale, nb, boxes, indices_in, gm.begin, gm.end, indices_out,
                  bases[0] + left_counts[lid], bases[1] + right_counts[lid]);
}

#define REEL_DEFINE_PARTITION_KERNEL(name)                                                  \
    __kernel __attribute__((reqd_work_group_size(REEL_WG_LM, 1, 1))) void name(             \
        const int group_offset, __global const GroupMap* groups,                            \
        __global const StageTask* stage_tasks, __global const BuildTask* tasks,             \
        __global const SplitDecision* decisions, __global const Aabb* boxes,                \
        __global const int* indices_in, __global int* indices_out, __global int* cursors,   \
        const BuildParams params) {                                                         \
        __local int left_counts[REEL_WG_LM], right_counts[REEL_WG_LM], bases[2];           \
        partition_share(group_offset + (int)get_group_id(0), groups, stage_tasks, tasks,    \
                        decisions, boxes, indices_in, indices_out, cursors, left_counts,    \
                        right_counts, bases, params);                                       \
    }

REEL_DEFINE_PARTITION_KERNEL(partition_large)
REEL_DEFINE_PARTITION_KERNEL(partition_medium)
