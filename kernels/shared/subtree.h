#ifndef REEL_SHARED_SUBTREE_H
#define REEL_SHARED_SUBTREE_H
/* The small stage: a node of fewer than small_threshold triangles is finished in one go, its
 * whole subtree built by one work-item (kernels/build/small_stage.h, after the last level) or by
 * the binned-cpu builder, which call this very function, so the two agree by construction.
 * The level-by-level stages pay per node and per level for what is cheap here: every split
 * below works on the node's own range of boxes and ids (in cache on a CPU), and no task
 * queue, emission pass or launch is needed per level.
 *
 * The same decisions as the level stages: bins over the node's centroid bounds
 * (bins_for_count), choose_split() (kernels/shared/sah.h), a child of at most leaf_size
 * triangles a leaf at once, the depth cap. Numbering: the subtree's root is node 0 of `nodes`;
 * a node that splits gets the next free pair when it is taken from the stack, and the left
 * child is taken first (depth-first, so children sit near their parents). Inner nodes link to
 * local indices; place_subtrees in kernels/build/small_stage.h (and the host builder) move them
 * to their final slots. Leaves give positions in the final triangle index array: first +
 * offset, their ids written there sorted (the copy's order is that of the partition that
 * made the node, which need not be deterministic; a leaf's set of triangles is). */

#include "aabb.h"
#include "bin.h"
#include "bin_mapping.h"
#include "build_params.h"
#include "bvh_node.h"
#include "leaf_ids.h"
#include "sah.h"

/* A node of the subtree still to be processed: boxes/ids[lo, lo + count). */
typedef struct SubtreeItem {
    i32 node; /* local index */
    i32 lo;
    i32 count;
    i32 depth;
    Aabb centroids;
} SubtreeItem;

/* A leaf over boxes/ids[lo, lo + count): its box (unless its bins gave it already) and its
 * ids, sorted, at leaf_ids[lo..]. */
REEL_INLINE void subtree_leaf(REEL_GLOBAL BvhNode* n, REEL_GLOBAL const Aabb* boxes,
                              REEL_GLOBAL const i32* ids, i32 lo, i32 count, i32 first,
                              REEL_GLOBAL i32* leaf_ids, int set_box) {
    if (set_box) bvh_node_set_box(n, boxes_union(boxes + lo, count));
    copy_ids_sorted(leaf_ids + lo, ids + lo, count);
    n->left_or_first = first + lo;
    n->count = count;
}

/* Bins the node's boxes[lo, lo + count) into bins[0, 3 * nb) and keeps each triangle's bins
 * in bins_of; returns its id range where an id split can follow (bin_needs_id_range), else
 * an empty one. */
REEL_INLINE IdRange subtree_bin(REEL_GLOBAL const Aabb* boxes, REEL_GLOBAL const i32* ids,
                                REEL_GLOBAL u32* bins_of, const SubtreeItem it, i32 nb,
                                REEL_BINS_SPACE Bin* bins) {
    const BinMapping m = bin_mapping_for(it.centroids, nb);
    for (i32 b = 0; b < 3 * nb; ++b) bins[b] = bin_empty();
    for (i32 k = it.lo; k < it.lo + it.count; ++k) {
        const Aabb box = boxes[k];
        const BinIndex3 b = bin_index3(aabb_centroid(box), m.lo, m.scale, nb);
        bins_of[k] = b.packed;
        bin_add_box(&bins[bin_slot(0, b.x, nb)], box);
        bin_add_box(&bins[bin_slot(1, b.y, nb)], box);
        bin_add_box(&bins[bin_slot(2, b.z, nb)], box);
    }
    IdRange range = id_range_empty();
    if (bin_mapping_needs_ids(m))
        for (i32 k = it.lo; k < it.lo + it.count; ++k) range = id_range_add(range, ids[k]);
    return range;
}

/* Partitions the node in place by decision d (SAH or INDEX): left ids to the front, keeping
 * the three arrays in step; returns the left count and writes the children's centroid bounds
 * (an index split's keep the node's). A triangle's side is its bin on the split axis, as the
 * binning found it (what goes_left() would compute again from the centroid). Every triangle
 * is classified once, so the children's centroid bounds are gathered here (bins keep none:
 * that would double the binning's read-modify-writes). */
REEL_INLINE i32 subtree_partition(REEL_GLOBAL Aabb* boxes, REEL_GLOBAL i32* ids,
                                  REEL_GLOBAL u32* bins_of, const SubtreeItem it,
                                  const SplitDecision d, Aabb* child_centroids) {
    const i32 shift = 8 * d.axis;
    Aabb left_centroids = aabb_empty(), right_centroids = aabb_empty();
    i32 i = it.lo, j = it.lo + it.count - 1;
    while (i <= j) {
        const Aabb bi = boxes[i];
        const f32x4 c = aabb_centroid(bi);
        const u32 packed = bins_of[i];
        const i32 left = d.mode == REEL_SPLIT_INDEX ? ids[i] <= d.position
                                                    : (i32)((packed >> shift) & 0xFFu) < d.position;
        if (left) {
            left_centroids = aabb_grow_point(left_centroids, c);
            ++i;
            continue;
        }
        right_centroids = aabb_grow_point(right_centroids, c);
        boxes[i] = boxes[j];
        boxes[j] = bi;
        const i32 ti = ids[i];
        ids[i] = ids[j];
        ids[j] = ti;
        bins_of[i] = bins_of[j];
        bins_of[j] = packed;
        --j;
    }
    const int by_sah = d.mode == REEL_SPLIT_SAH;
    child_centroids[0] = by_sah ? left_centroids : it.centroids;
    child_centroids[1] = by_sah ? right_centroids : it.centroids;
    return i - it.lo;
}

/* Builds the subtree over boxes/ids[0, count) (ids are triangle ids, boxes their boxes; both
 * are reordered in place) whose root has centroid bounds `centroids` and sits at `depth` of
 * the whole tree. Writes nodes[0 .. used) and leaf_ids[0, count); `bins` holds 3 *
 * bins_for_count(count) bins of scratch, and bins_of[0, count) each triangle's bins on the
 * three axes, 8 bits each, kept by the binning for the partition that follows. Returns the
 * number of nodes used; *deepest gets the depth of its deepest leaf in the whole tree. */
REEL_INLINE i32 build_subtree(REEL_GLOBAL Aabb* boxes, REEL_GLOBAL i32* ids,
                              REEL_GLOBAL u32* bins_of, i32 count, Aabb centroids, i32 depth,
                              i32 first, BuildParams p, REEL_GLOBAL BvhNode* nodes,
                              REEL_GLOBAL i32* leaf_ids, REEL_BINS_SPACE Bin* bins, i32* deepest) {
    /* Depth-first with the left child on top: at most one pending right sibling per level
     * below the root, and the depth cap bounds the levels. */
    SubtreeItem stack[REEL_MAX_DEPTH_LIMIT + 1];
    i32 sp = 0, used = 1;
    *deepest = depth;
    stack[sp].node = 0;
    stack[sp].lo = 0;
    stack[sp].count = count;
    stack[sp].depth = depth;
    stack[sp].centroids = centroids;
    ++sp;
    while (sp > 0) {
        const SubtreeItem it = stack[--sp];
        REEL_GLOBAL BvhNode* node = &nodes[it.node];
        if (it.depth > *deepest) *deepest = it.depth; /* only leaves end a path */
        if (it.count <= p.leaf_size) {
            subtree_leaf(node, boxes, ids, it.lo, it.count, first, leaf_ids, 1);
            continue;
        }
        const i32 nb = bins_for_count(it.count, p);
        const IdRange range = subtree_bin(boxes, ids, bins_of, it, nb, bins);
        const Aabb box = bins_total_box(bins, nb);
        bvh_node_set_box(node, box);
        const SplitDecision d =
            choose_split(bins, nb, range, box, it.centroids, it.count, it.depth, p);
        if (d.mode == REEL_SPLIT_LEAF) {
            subtree_leaf(node, boxes, ids, it.lo, it.count, first, leaf_ids, 0);
            continue;
        }
        Aabb child_centroids[2];
        const i32 nl = subtree_partition(boxes, ids, bins_of, it, d, child_centroids);
        const i32 pair = used;
        used += 2;
        node->left_or_first = pair;
        node->count = 0;
        /* Right first onto the stack, so the left child is taken (and numbered) next. */
        stack[sp].node = pair + 1;
        stack[sp].lo = it.lo + nl;
        stack[sp].count = it.count - nl;
        stack[sp].depth = it.depth + 1;
        stack[sp].centroids = child_centroids[1];
        ++sp;
        stack[sp].node = pair;
        stack[sp].lo = it.lo;
        stack[sp].count = nl;
        stack[sp].depth = it.depth + 1;
        stack[sp].centroids = child_centroids[0];
        ++sp;
    }
    return used;
}

#endif
