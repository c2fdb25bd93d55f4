/* The hierarchy bottom-up, one launch per level from the deepest: each node's box, and
 * whether it is emitted as a leaf of all its triangles, by the SAH (kernels/shared/sah.h's
 * cost model): a node of at most max_leaf_size triangles is when that costs no more than its
 * subtree. (A node of at most leaf_size triangles never split: it is a leaf already.) Morton splits
 * ignore the SAH; this is where it has its say, on the nodes near the leaves. */
#ifndef REEL_KERNEL_LBVH_SUMMARIZE_H
#define REEL_KERNEL_LBVH_SUMMARIZE_H

#include "../../shared/aabb.h"
#include "../../shared/build_params.h"
#include "../../shared/lbvh_types.h"
#include "../../shared/sah.h"
#include "item_range.h"

/* Component by component, not through vload3/vstore3: Oclgrind 21.10 cannot run a kernel in
 * which those out-of-line built-ins take the fields of an inlined struct (kernels/NOTES.md). */
REEL_INLINE Aabb summary_box(const LbvhSummary s) {
    Aabb b;
    b.lo = (f32x4)(s.lo[0], s.lo[1], s.lo[2], 0.0f);
    b.hi = (f32x4)(s.hi[0], s.hi[1], s.hi[2], 0.0f);
    return b;
}

REEL_INLINE LbvhSummary make_summary(const Aabb box, const float cost, const i32 height) {
    LbvhSummary s;
    s.lo[0] = box.lo.x;
    s.lo[1] = box.lo.y;
    s.lo[2] = box.lo.z;
    s.hi[0] = box.hi.x;
    s.hi[1] = box.hi.y;
    s.hi[2] = box.hi.z;
    s.cost = cost;
    s.height = height;
    return s;
}

REEL_INLINE LbvhSummary summarize_leaf(const LbvhNode node, __global const i32* ids,
                                       __global const Aabb* boxes, const float inv_extent,
                                       const BuildParams params) {
    Aabb box = aabb_empty();
    for (i32 j = node.first; j <= node.last; ++j) box = aabb_union(box, boxes[ids[j]]);
    const float count = (float)lbvh_node_count(node);
    return make_summary(box, params.k_intersect * count * scaled_half_area(box, inv_extent), 0);
}

REEL_INLINE LbvhSummary summarize_inner(const LbvhNode node, const LbvhSummary left,
                                        const LbvhSummary right, const float inv_extent,
                                        const BuildParams params) {
    const i32 count = lbvh_node_count(node);
    const Aabb box = aabb_union(summary_box(left), summary_box(right));
    const float area = scaled_half_area(box, inv_extent);
    const float split_cost = params.k_traversal * area + left.cost + right.cost;
    const float leaf_cost = params.k_intersect * (float)count * area;
    if (count <= params.max_leaf_size && leaf_cost <= split_cost)
        return make_summary(box, leaf_cost, 0);
    return make_summary(box, split_cost, 1 + max(left.height, right.height));
}

/* sizes[i]: the BvhNodes the subtree of node i is emitted as (1 for a leaf), which place the
 * subtrees depth-first (emit.h). */
REEL_INLINE void summarize_level_item(const i32 level, __global const LbvhLevel* levels,
                                      __global const LbvhNode* nodes, __global const i32* ids,
                                      __global const Aabb* boxes, __global const Aabb* root_box,
                                      const BuildParams params, __global LbvhSummary* summaries,
                                      __global i32* sizes) {
    const LbvhLevel lv = levels[level];
    const float inv_extent = inverse_largest_extent(*root_box);
    const ItemRange r = item_range(lv.start, lv.count);
    for (i32 i = r.begin; i < r.end; ++i) {
        const LbvhNode node = nodes[i];
        const LbvhSummary s = node.child < 0
                                  ? summarize_leaf(node, ids, boxes, inv_extent, params)
                                  : summarize_inner(node, summaries[node.child],
                                                    summaries[node.child + 1], inv_extent, params);
        summaries[i] = s;
        sizes[i] = s.height == 0 ? 1 : 1 + sizes[node.child] + sizes[node.child + 1];
    }
}

#endif
