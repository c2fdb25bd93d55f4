/* The trace-time layout of kernels/shared/wide_node.h, derived on the device from the
 * builder's binary BVH after every build (renderer/trace/wide_layout.cpp runs these), one
 * collapse_plan + collapse_emit pair per level of the wide tree, top down: every queued
 * binary node becomes one WideNode whose children are found by opening, while fewer than
 * REEL_WIDE, the inner candidate with the largest surface area (the SAH's measure of how
 * often a ray enters it; Wald, Benthin and Boulos, "Getting Rid of Packets", 2008, collapse a
 * binary SAH tree the same way). Its inner children are queued for the next level.
 *
 * Determinism: a level's nodes are numbered in queue order and its inner children get
 * consecutive next-level slots by an exclusive scan over work-items in group order, so the
 * same binary tree always gives the same bytes. No atomics. Work-items take contiguous
 * chunks (strided loops are slower on PoCL: kernels/NOTES.md). */

#include "../shared/bvh_node.h"
#include "../shared/wide_node.h"

#define REEL_WG_COLLAPSE 64

/* A work-item collapses this many queued nodes side by side, one opening step for all of
 * them at a time: their node loads are independent, so the core overlaps their cache misses
 * instead of waiting for each node's chain of REEL_WIDE dependent loads in turn. */
#define REEL_COLLAPSE_BLOCK 8

/* A hint to start loading the cache line at p. The opening below is a chain of dependent
 * loads (a candidate is only known once its parent is read), so each step waited for its
 * children's line; prefetching every inner candidate's children as soon as it is known puts
 * that wait one opening step earlier, where the block's other nodes hide it. OpenCL C's
 * prefetch() is a no-op on PoCL, so the clang builtin is used, but only where the host says
 * it lowers (-D REEL_PREFETCH, ClContext::build_options): every clang front end has the
 * builtin, and SPIR-V and Oclgrind reject the intrinsic it becomes. */
#ifdef REEL_PREFETCH
#define REEL_PREFETCH_LINE(p) __builtin_prefetch(p)
#else
#define REEL_PREFETCH_LINE(p) ((void)(p))
#endif

/* Both lines of the sibling pair below inner node n: the device builder allocates pairs after
 * the root (node 0), so a pair starts at an odd index and its 64 bytes straddle two lines. */
REEL_INLINE void prefetch_children(__global const BvhNode* nodes, BvhNode n) {
    if (n.count != 0) return;
    REEL_PREFETCH_LINE(&nodes[n.left_or_first]);
    REEL_PREFETCH_LINE(&nodes[n.left_or_first + 1]);
}

/* Half the surface area of a node's box: the ranking of the greedy opening. */
REEL_INLINE float half_area(BvhNode n) {
    const float dx = n.max_x - n.min_x, dy = n.max_y - n.min_y, dz = n.max_z - n.min_z;
    return dx * dy + dy * dz + dz * dx;
}

/* The contiguous chunk [*lo, *hi) of `size` items of this work-item. */
REEL_INLINE void collapse_chunk(int size, int* lo, int* hi) {
    const int items = (int)get_global_size(0);
    const int per = (size + items - 1) / items;
    *lo = min(size, (int)get_global_id(0) * per);
    *hi = min(size, *lo + per);
}

/* For every queued binary node of the level: its children (up to REEL_WIDE, by greedy opening;
 * a leaf root, in a scene of at most leaf_size triangles, is its own single child), written
 * as the WideNode's boxes and counts at level_base + queue position. sets[e] keeps per lane
 * what collapse_emit needs for the child links: the binary id of an inner child (> 0), the
 * final link of a leaf (< 0) or 0 for an empty lane. item_inner / group_inner count the inner
 * children (the next level's nodes) per work-item and per group for collapse_emit's scan. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_COLLAPSE, 1, 1))) void collapse_plan(
    const int level_size, const int level_base, __global const int* queue,
    __global const BvhNode* nodes, __global WideNode* out, __global int8* sets,
    __global int* item_inner, __global int* group_inner) {
    __local int counts[REEL_WG_COLLAPSE];
    int lo, hi;
    collapse_chunk(level_size, &lo, &hi);
    int inner_count = 0;
    for (int e0 = lo; e0 < hi; e0 += REEL_COLLAPSE_BLOCK) {
        const int m = min(REEL_COLLAPSE_BLOCK, hi - e0);
        /* Per candidate: its binary node, its left child and its rank (half its box area if
         * inner: the SAH's measure of how often a ray enters it; -1 for a leaf, never
         * opened). Only what the opening needs; the boxes are read again for the output. */
        int id[REEL_COLLAPSE_BLOCK][REEL_WIDE], left[REEL_COLLAPSE_BLOCK][REEL_WIDE];
        float rank[REEL_COLLAPSE_BLOCK][REEL_WIDE];
        int size[REEL_COLLAPSE_BLOCK], stopped[REEL_COLLAPSE_BLOCK];
        for (int j = 0; j < m; ++j) {
            const int root = queue[e0 + j];
            const BvhNode n = nodes[root];
            id[j][0] = root;
            left[j][0] = n.left_or_first;
            rank[j][0] = n.count == 0 ? 0.0f : -1.0f;
            prefetch_children(nodes, n);
            size[j] = 1;
            stopped[j] = 0;
        }
        /* REEL_WIDE - 1 openings: the root (the only candidate), then the largest inner ones.
         * Ties in rank open the lower lane, so the result is a function of the tree. A node
         * whose candidates are all leaves is done; the block stops when all are. */
        int open = m; /* nodes of the block that may still open a candidate */
        for (int step = 0; step < REEL_WIDE - 1 && open > 0; ++step) {
            int pick[REEL_COLLAPSE_BLOCK];
            for (int j = 0; j < m; ++j) {
                pick[j] = -1;
                if (stopped[j]) continue;
                int best = -1;
                float best_rank = -1.0f;
                for (int k = 0; k < size[j]; ++k) {
                    const float r = rank[j][k];
                    best = r > best_rank ? k : best;
                    best_rank = fmax(r, best_rank);
                }
                pick[j] = best;
                if (best < 0) {
                    stopped[j] = 1;
                    --open;
                }
            }
            for (int j = 0; j < m; ++j) {
                const int best = pick[j];
                if (best < 0) continue;
                const int c = left[j][best], s = size[j];
                const BvhNode l = nodes[c], r = nodes[c + 1];
                id[j][best] = c;
                id[j][s] = c + 1;
                left[j][best] = l.left_or_first;
                left[j][s] = r.left_or_first;
                rank[j][best] = l.count == 0 ? half_area(l) : -1.0f;
                rank[j][s] = r.count == 0 ? half_area(r) : -1.0f;
                prefetch_children(nodes, l);
                prefetch_children(nodes, r);
                size[j] = s + 1;
            }
        }
        for (int j = 0; j < m; ++j) {
            /* Stored lane by lane: a vector load right after scalar stores to the same bytes
             * would wait for them (no store-to-load forwarding). */
            __global WideNode* o = &out[level_base + e0 + j];
            __global int* link = (__global int*)(sets + e0 + j);
            for (int k = 0; k < REEL_WIDE; ++k) {
                if (k >= size[j]) {
                    o->bounds[0][k] = o->bounds[2][k] = o->bounds[4][k] = INFINITY;
                    o->bounds[1][k] = o->bounds[3][k] = o->bounds[5][k] = -INFINITY;
                    o->count[k] = 0;
                    link[k] = 0;
                    continue;
                }
                const int nid = id[j][k];
                const BvhNode n = nodes[nid];
                o->bounds[0][k] = n.min_x;
                o->bounds[1][k] = n.max_x;
                o->bounds[2][k] = n.min_y;
                o->bounds[3][k] = n.max_y;
                o->bounds[4][k] = n.min_z;
                o->bounds[5][k] = n.max_z;
                o->count[k] = n.count;
                if (n.count > 0) {
                    link[k] = ~wide_leaf_payload(n.left_or_first, n.count, nid);
                } else {
                    link[k] = nid;
                    ++inner_count;
                }
            }
        }
    }
    const int lid = (int)get_local_id(0);
    item_inner[get_global_id(0)] = inner_count;
    counts[lid] = inner_count;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        int sum = 0;
        for (int w = 0; w < REEL_WG_COLLAPSE; ++w) sum += counts[w];
        group_inner[get_group_id(0)] = sum;
    }
}

/* The child links of the level's nodes: inner children get the next level's node indices
 * (from next_base, in queue order, and within a node by binary id) and are queued for it. The last
 * group stores the next level's size in *next_size (the host reads it to size the next launches).
 * Nothing is queued past `capacity` nodes: only a graph that is not a tree gets there, and the host
 * then sees the size and throws. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_COLLAPSE, 1, 1))) void collapse_emit(
    const int level_size, const int level_base, const int next_base, const int capacity,
    __global const int8* sets, __global const int* item_inner, __global const int* group_inner,
    __global WideNode* out, __global int* next_queue, __global int* next_size) {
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
        /* Inner children get their slots in binary-node order, not lane order: siblings of
         * the binary tree (adjacent ids, and so are their subtrees) are then neighbours in the
         * next level's queue, and the next collapse_plan finds their nodes in shared cache
         * lines. A child's place is the number of the node's inner children with smaller
         * ids (ids are distinct). */
        const int8 links = sets[e];
        const int8 inner = links > (int8)(0);
        int link[REEL_WIDE];
        vstore8(links, 0, link);
        __global int* child = out[level_base + e].child;
        int inner_count = 0;
        for (int k = 0; k < REEL_WIDE; ++k) {
            if (link[k] <= 0) {
                child[k] = link[k];
                continue;
            }
            const int8 below = inner & (links < (int8)(link[k])); /* -1 per smaller id */
            const int4 b4 = below.lo + below.hi;
            const int2 b2 = b4.lo + b4.hi;
            const int s = slot - (b2.x + b2.y);
            if (s < capacity - next_base) next_queue[s] = link[k];
            child[k] = next_base + s;
            ++inner_count;
        }
        slot += inner_count;
    }
}
