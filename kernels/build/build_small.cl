/* build_small: the small stage (uses count_sides/scatter_sides from partition.cl) (nodes under small_threshold triangles), one work-group per
 * node and no cross-group step: bin, choose the split and partition, all in one launch.
 * The partition here needs no atomics: the group owns the whole node, so a local scan over
 * work-items gives every triangle its slot in a fixed order. */

__kernel __attribute__((reqd_work_group_size(REEL_WG_SMALL, 1, 1))) void build_small(
    __global const int* small_tasks, __global const BuildTask* tasks, const BuildParams params,
    __global const Aabb* boxes, __global const int* indices_in, __global int* indices_out,
    __global BvhNode* nodes, __global SplitDecision* decisions, __global int* cursors) {
    __local Bin scratch[REEL_BIN_ROWS(REEL_WG_SMALL) * REEL_BINS3];
    __local BinHeader ids[REEL_WG_SMALL];
    __local SplitDecision decision;
    __local int left_counts[REEL_WG_SMALL], right_counts[REEL_WG_SMALL];
    const int task = small_tasks[get_group_id(0)];
    const BuildTask t = tasks[task];
    const int begin = t.begin, end = t.begin + t.count;
    const int nb = bins_for_count(t.count, params);
    const BinMapping3 m = bin_mapping_for(t.centroids, nb);
    bin_group_share(boxes, indices_in, begin, end, nb, scratch, ids, m);

    const int lid = (int)get_local_id(0);
    if (lid == 0) {
        const Aabb box = bins_total_box(scratch, nb);
        write_node_box(&nodes[t.node], box);
        decision = choose_split(scratch, nb, ids[0], box, t.centroids, t.count, t.depth, params);
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    const SplitDecision d = decision;
    if (d.mode == REEL_SPLIT_LEAF) {
        if (lid == 0) decisions[task] = d;
        return;
    }
    const float lo = m.lo[d.axis], scale = m.scale[d.axis];
    const int2 sides = count_sides(d, lo, scale, nb, boxes, indices_in, begin, end);
    left_counts[lid] = sides.x;
    right_counts[lid] = sides.y;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        int sl = 0, sr = 0;
        for (int w = 0; w < REEL_WG_SMALL; ++w) {
            const int l = left_counts[w], r = right_counts[w];
            left_counts[w] = sl;
            right_counts[w] = sr;
            sl += l;
            sr += r;
        }
        SplitDecision out = d;
        out.left_count = sl;
        decisions[task] = out;
        cursors[2 * task] = begin + sl;
        cursors[2 * task + 1] = begin + sl;
        /* right side starts after all left triangles */
        for (int w = 0; w < REEL_WG_SMALL; ++w) right_counts[w] += sl;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    scatter_sides(d, lo, scale, nb, boxes, indices_in, begin, end, indices_out,
                  begin + left_counts[lid], begin + right_counts[lid]);
}
