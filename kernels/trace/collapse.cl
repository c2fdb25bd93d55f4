/* The trace-time layout of kernels/shared/bvh4_node.h, derived on the device from the
 * builder's binary BVH after every build (renderer/bvh4_layout.cpp runs these):
 *
 * - collapse_plan / collapse_emit, once per level of the 4-wide tree, top down: every queued
 *   binary node becomes one Bvh4Node whose children are found by opening, while fewer than
 *   four, the inner candidate with the largest surface area (the SAH's measure of how often
 *   a ray enters it; Wald, Benthin and Boulos, "Getting Rid of Packets", 2008, collapse a
 *   binary SAH tree the same way). Inner children are queued for the next level.
 * - gather_leaf_triangles: the triangles copied into leaf order, so that a leaf reads its
 *   triangles contiguously instead of through the index array.
 *
 * Determinism: a level's nodes are numbered in queue order and its inner children get
 * consecutive next-level slots by an exclusive scan over work-items in group order, so the
 * same binary tree always gives the same bytes. No atomics. Work-items take contiguous
 * chunks (POCL_NOTES.md: strided loops are 3-9x slower on PoCL). */

#include "../shared/bvh4_node.h"
#include "../shared/bvh_node.h"
#include "../shared/primitive.h"

#define REEL_WG_COLLAPSE 64

/* Half the surface area of a node's box: the ranking of the greedy opening. */
REEL_INLINE float half_area(BvhNode n) {
    const float dx = n.max_x - n.min_x, dy = n.max_y - n.min_y, dz = n.max_z - n.min_z;
    return dx * dy + dy * dz + dz * dx;
}

/* The binary nodes that become the children of the 4-wide node made from binary node
 * `root` (-1 in unused lanes). A leaf root (a scene of at most leaf_size triangles) is its
 * own single child. Ties in area open the lower lane, so the result is a function of the tree. */
REEL_INLINE int4 collapse_children(__global const BvhNode* nodes, int root) {
    const BvhNode r = nodes[root];
    if (r.count > 0) return (int4)(root, -1, -1, -1);
    int c[4] = {r.left_or_first, r.left_or_first + 1, -1, -1};
    float area[4];
    int inner[4];
    for (int k = 0; k < 2; ++k) {
        const BvhNode n = nodes[c[k]];
        inner[k] = n.count == 0;
        area[k] = half_area(n);
    }
    for (int size = 2; size < 4; ++size) {
        int best = -1;
        float best_area = -1.0f;
        for (int k = 0; k < size; ++k) {
            if (inner[k] && area[k] > best_area) {
                best_area = area[k];
                best = k;
            }
        }
        if (best < 0) break;
        const int left = nodes[c[best]].left_or_first;
        c[best] = left;
        c[size] = left + 1;
        const BvhNode l = nodes[left], rr = nodes[left + 1];
        inner[best] = l.count == 0;
        area[best] = half_area(l);
        inner[size] = rr.count == 0;
        area[size] = half_area(rr);
    }
    return (int4)(c[0], c[1], c[2], c[3]);
}

REEL_INLINE int is_inner_child(__global const BvhNode* nodes, int c) {
    return c >= 0 && nodes[c].count == 0;
}

/* The contiguous chunk [*lo, *hi) of `size` items of this work-item. */
REEL_INLINE void collapse_chunk(int size, int* lo, int* hi) {
    const int items = (int)get_global_size(0);
    const int per = (size + items - 1) / items;
    *lo = min(size, (int)get_global_id(0) * per);
    *hi = min(size, *lo + per);
}

/* Children of every queued node of the level, and per work-item and per group the number
 * of inner children (the next level's nodes) that collapse_emit turns into offsets. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_COLLAPSE, 1, 1))) void collapse_plan(
    const int level_size, __global const int* queue, __global const BvhNode* nodes,
    __global int4* sets, __global int* item_inner, __global int* group_inner) {
    __local int counts[REEL_WG_COLLAPSE];
    int lo, hi;
    collapse_chunk(level_size, &lo, &hi);
    int inner = 0;
    for (int e = lo; e < hi; ++e) {
        const int4 set = collapse_children(nodes, queue[e]);
        sets[e] = set;
        inner += is_inner_child(nodes, set.x) + is_inner_child(nodes, set.y) +
                 is_inner_child(nodes, set.z) + is_inner_child(nodes, set.w);
    }
    const int lid = (int)get_local_id(0);
    item_inner[get_global_id(0)] = inner;
    counts[lid] = inner;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        int sum = 0;
        for (int w = 0; w < REEL_WG_COLLAPSE; ++w) sum += counts[w];
        group_inner[get_group_id(0)] = sum;
    }
}

/* Writes the level's nodes at level_base + queue position and queues their inner children
 * for the next level, which starts at node next_base. The last group stores the next
 * level's size in *next_size (the host reads it to size the next launches). Nothing is
 * queued past `capacity` nodes: only a graph that is not a tree gets there, and the host
 * then sees the size and throws. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_COLLAPSE, 1, 1))) void collapse_emit(
    const int level_size, const int level_base, const int next_base, const int capacity,
    __global const int4* sets, __global const int* item_inner, __global const int* group_inner,
    __global const BvhNode* nodes, __global Bvh4Node* out, __global int* next_queue,
    __global int* next_size) {
    __local int offsets[REEL_WG_COLLAPSE];
    const int lid = (int)get_local_id(0), group = (int)get_group_id(0);
    if (lid == 0) {
        int base = 0;
        for (int g = 0; g < group; ++g) base += group_inner[g];
        for (int w = 0; w < REEL_WG_COLLAPSE; ++w) {
            offsets[w] = base;
            base += item_inner[group * REEL_WG_COLLAPSE + w];
        }
        if (group == (int)get_num_groups(0) - 1) *next_size = base;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    int slot = offsets[lid];
    int lo, hi;
    collapse_chunk(level_size, &lo, &hi);
    for (int e = lo; e < hi; ++e) {
        int c[4];
        vstore4(sets[e], 0, c);
        float b[6][4];
        int child[4], count[4];
        for (int k = 0; k < 4; ++k) {
            if (c[k] < 0) {
                b[0][k] = b[2][k] = b[4][k] = INFINITY;
                b[1][k] = b[3][k] = b[5][k] = -INFINITY;
                child[k] = 0;
                count[k] = 0;
                continue;
            }
            const BvhNode n = nodes[c[k]];
            b[0][k] = n.min_x;
            b[1][k] = n.max_x;
            b[2][k] = n.min_y;
            b[3][k] = n.max_y;
            b[4][k] = n.min_z;
            b[5][k] = n.max_z;
            if (n.count > 0) {
                child[k] = ~n.left_or_first;
                count[k] = n.count;
            } else {
                child[k] = next_base + slot;
                count[k] = 0;
                if (slot < capacity - next_base) next_queue[slot] = c[k];
                ++slot;
            }
        }
        Bvh4Node o;
        for (int i = 0; i < 6; ++i) o.bounds[i] = vload4(0, b[i]);
        vstore4(vload4(0, child), 0, o.child);
        vstore4(vload4(0, count), 0, o.count);
        out[level_base + e] = o;
    }
}

/* leaf_triangles[p] = triangles[tri_indices[p]] for every position p of every leaf, with the
 * scene index in v0.w and the last-of-leaf flag in v1.w (bvh4_node.h). Each leaf covers its
 * own positions, so every position is written exactly once. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_COLLAPSE, 1, 1))) void gather_leaf_triangles(
    const int node_count, __global const BvhNode* nodes, __global const int* tri_indices,
    __global const Triangle* triangles, __global Triangle* leaf_triangles) {
    int lo, hi;
    collapse_chunk(node_count, &lo, &hi);
    for (int i = lo; i < hi; ++i) {
        const BvhNode n = nodes[i];
        for (int j = 0; j < n.count; ++j) {
            const int p = n.left_or_first + j;
            const int prim = tri_indices[p];
            Triangle t = triangles[prim];
            t.v0.w = as_float(prim);
            t.v1.w = j == n.count - 1 ? REEL_LEAF_LAST : 0.0f;
            leaf_triangles[p] = t;
        }
    }
}
