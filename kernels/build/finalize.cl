/* finalize_leaves: one work-item per node after the last level. Copies each leaf's indices
 * from whichever ping-pong buffer its level left them in (REEL_AUX_PARITY) into the output
 * array, sorted, so the output is byte-identical however the partition's atomics were
 * ordered; and computes the boxes of leaves made at emission (REEL_AUX_NEEDS_BOX). The
 * leaves of small subtrees are final already (REEL_AUX_FINAL). */

__kernel __attribute__((reqd_work_group_size(REEL_WG_PLAN, 1, 1))) void finalize_leaves(
    const int node_count, __global BvhNode* nodes, __global const int* node_aux,
    __global const int* indices0, __global const int* indices1, __global const Aabb* boxes0,
    __global const Aabb* boxes1, __global int* out) {
    const int i = (int)get_global_id(0);
    if (i >= node_count) return;
    const int count = nodes[i].count;
    if (count == 0) return;
    const int first = nodes[i].left_or_first, aux = node_aux[i];
    if (aux & REEL_AUX_FINAL) return;
    __global const int* src = (aux & REEL_AUX_PARITY) ? indices1 : indices0;
    __global const Aabb* src_boxes = (aux & REEL_AUX_PARITY) ? boxes1 : boxes0;
    for (int k = 0; k < count; ++k) { /* insertion sort while copying */
        const int id = src[first + k];
        int j = k;
        while (j > 0 && out[first + j - 1] > id) {
            out[first + j] = out[first + j - 1];
            --j;
        }
        out[first + j] = id;
    }
    if (aux & REEL_AUX_NEEDS_BOX) {
        Aabb box = aabb_empty();
        for (int k = 0; k < count; ++k) box = aabb_union(box, src_boxes[first + k]);
        bvh_node_set_box(&nodes[i], box);
    }
}
