/* finalize_leaves: one work-item per node after the last level. Copies each leaf's indices
 * from whichever ping-pong buffer its level left them in (REEL_AUX_PARITY) into the output
 * array, sorted, so the output is byte-identical however the partition's atomics were
 * ordered; and computes the boxes of leaves made at emission (REEL_AUX_NEEDS_BOX). The
 * leaves of small subtrees are final already (REEL_AUX_FINAL). */
#ifndef REEL_KERNEL_FINALIZE_H
#define REEL_KERNEL_FINALIZE_H

#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "../shared/leaf_ids.h"

REEL_INLINE void finalize_leaf(const int i, __global BvhNode* nodes, __global const int* node_aux,
                               __global const int* indices0, __global const int* indices1,
                               __global const Aabb* boxes0, __global const Aabb* boxes1,
                               __global int* out) {
    const int count = nodes[i].count;
    if (count == 0) return;
    const int first = nodes[i].left_or_first, aux = node_aux[i];
    if (aux & REEL_AUX_FINAL) return;
    __global const int* src = (aux & REEL_AUX_PARITY) ? indices1 : indices0;
    __global const Aabb* src_boxes = (aux & REEL_AUX_PARITY) ? boxes1 : boxes0;
    copy_ids_sorted(out + first, src + first, count);
    if (aux & REEL_AUX_NEEDS_BOX)
        bvh_node_set_box(&nodes[i], boxes_union(src_boxes + first, count));
}

#endif
