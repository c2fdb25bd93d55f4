#ifndef REEL_TRACE_TRAVERSE_BVH4_H
#define REEL_TRACE_TRAVERSE_BVH4_H
/* Traversal of the 4-wide trace-time tree (kernels/shared/bvh4_node.h). One node fetch tests four
 * child boxes with float4 arithmetic (PoCL runs each work-item as scalar code, so this in-ray SIMD
 * is the vectorisation there is); the hit children are sorted by entry distance with a branch-free
 * network, the nearest is visited next and the others are pushed far to near, each with its entry
 * distance, so a subtree that starts behind the closest hit so far is popped and dropped without a
 * node fetch. */

/* Included by traverse.h, which defines SceneGeometry. */

/* Each 4-wide level consumes at least one binary level, so the tree is at most as deep as
 * the builder's depth cap (64, BuildSettings::max_depth); a node defers at most three
 * children. +4 leaves room for the unconditional stores of the branch-free pushes. */
#define REEL_BVH4_STACK (3 * 65 + 4)

/* The ray as the slab tests use it, with each axis' entry plane picked once per ray by the
 * sign of the direction (Williams et al., "An Efficient and Robust Ray-Box Intersection
 * Algorithm", 2005): bounds[near_x] is the plane the ray enters through, bounds[near_x ^ 1]
 * the one it leaves through. This is the choice slab_entry() of traverse_binary.h makes per
 * box, hoisted out of the loop. */
typedef struct BoxRay {
    float3 org, inv;
    int near_x, near_y, near_z;
} BoxRay;

REEL_INLINE BoxRay make_box_ray(const Ray* r) {
    BoxRay b;
    b.org = r->org;
    b.inv = r->inv_dir;
    b.near_x = r->inv_dir.x < 0.0f ? 1 : 0;
    b.near_y = r->inv_dir.y < 0.0f ? 3 : 2;
    b.near_z = r->inv_dir.z < 0.0f ? 5 : 4;
    return b;
}

/* Entry distances into the node's four boxes within [0, t_max], INFINITY where the box is
 * missed or the lane is empty (child 0: node 0 is the root, never a child). Lane by lane this
 * is slab_entry() of traverse_binary.h with the same rounding: (bound - org) * inv_dir, far
 * distances scaled by REEL_SLAB_FAR_SCALE, and a NaN (origin on the slab plane of a zero
 * direction component) ignored because the compare-selects keep the other operand. The
 * lane mask also keeps a NaN ray, for which every slab is ignored, out of empty lanes. */
REEL_INLINE float4 bvh4_entry(__global const Bvh4Node* n, const BoxRay* r, float t_max, int4 c) {
    const float4 near_x = (n->bounds[r->near_x] - r->org.x) * r->inv.x;
    const float4 near_y = (n->bounds[r->near_y] - r->org.y) * r->inv.y;
    const float4 near_z = (n->bounds[r->near_z] - r->org.z) * r->inv.z;
    const float4 far_x = ((n->bounds[r->near_x ^ 1] - r->org.x) * r->inv.x) * REEL_SLAB_FAR_SCALE;
    const float4 far_y = ((n->bounds[r->near_y ^ 1] - r->org.y) * r->inv.y) * REEL_SLAB_FAR_SCALE;
    const float4 far_z = ((n->bounds[r->near_z ^ 1] - r->org.z) * r->inv.z) * REEL_SLAB_FAR_SCALE;
    float4 enter = (float4)(0.0f), leave = (float4)(t_max);
    enter = select(enter, near_x, near_x > enter);
    enter = select(enter, near_y, near_y > enter);
    enter = select(enter, near_z, near_z > enter);
    leave = select(leave, far_x, far_x < leave);
    leave = select(leave, far_y, far_y < leave);
    leave = select(leave, far_z, far_z < leave);
    return select((float4)(INFINITY), enter, (enter <= leave) & (c != 0));
}

/* The tri_indices range of the leaf behind link `ref` (< 0), see bvh4_node.h: in the link
 * itself, or for a big leaf in its binary node. */
REEL_INLINE void bvh4_leaf_range(const SceneGeometry* g, int ref, int* first, int* count) {
    const int payload = ~ref, low = payload & 15;
    if (low != REEL_BVH4_BIG_LEAF) {
        *first = payload >> 4;
        *count = low + 1;
    } else {
        const BvhNode leaf = g->binary_nodes[payload >> 4];
        *first = leaf.left_or_first;
        *count = leaf.count;
    }
}

/* One comparator of the sorting network: orders lanes a and b by entry distance. */
#define REEL_SORT2(a, b)                      \
    {                                         \
        const int swap_ = t##b < t##a;        \
        const float t_ = swap_ ? t##b : t##a; \
        const int c_ = swap_ ? c##b : c##a;   \
        t##b = swap_ ? t##a : t##b;           \
        c##b = swap_ ? c##a : c##b;           \
        t##a = t_;                            \
        c##a = c_;                            \
    }

/* Closest hit with 0 < t < t_max; hit.prim = -1 on a miss. *overflow is set if the stack ever
 * overflowed (impossible for trees within the depth cap; reported, never silent). */
REEL_INLINE Hit closest_hit(const SceneGeometry* g, const Ray* r, float t_max, int* overflow) {
    Hit hit;
    hit.t = t_max;
    hit.b0 = hit.b1 = hit.b2 = 0.0f;
    hit.prim = -1;
    if (g->triangle_count == 0) return hit;
    const BoxRay br = make_box_ray(r);
    int stack_ref[REEL_BVH4_STACK];
    float stack_t[REEL_BVH4_STACK];
    int sp = 0;
    int ref = 0;
    for (;;) {
        if (ref >= 0) {
            __global const Bvh4Node* n = g->nodes + ref;
            const int4 c = vload4(0, n->child);
            const float4 t = bvh4_entry(n, &br, hit.t, c);
            float t0 = t.x, t1 = t.y, t2 = t.z, t3 = t.w;
            int c0 = c.x, c1 = c.y, c2 = c.z, c3 = c.w;
            REEL_SORT2(0, 1);
            REEL_SORT2(2, 3);
            REEL_SORT2(0, 2);
            REEL_SORT2(1, 3);
            REEL_SORT2(1, 2);
            if (t0 != INFINITY) {
                if (sp > REEL_BVH4_STACK - 4) {
                    *overflow = 1;
                } else {
                    /* Far to near, so the nearer deferred child is popped first. */
                    stack_ref[sp] = c3;
                    stack_t[sp] = t3;
                    sp += t3 != INFINITY;
                    stack_ref[sp] = c2;
                    stack_t[sp] = t2;
                    sp += t2 != INFINITY;
                    stack_ref[sp] = c1;
                    stack_t[sp] = t1;
                    sp += t1 != INFINITY;
                }
                ref = c0;
                continue;
            }
        } else {
            int first, count;
            bvh4_leaf_range(g, ref, &first, &count);
            for (int i = first; i < first + count; ++i) {
                const int prim = g->tri_indices[i];
                intersect_triangle(r, g->triangles[prim], prim, &hit);
            }
        }
        /* Pop the next subtree that may still hold a closer hit. */
        for (;;) {
            if (sp == 0) return hit;
            --sp;
            if (stack_t[sp] <= hit.t) break;
        }
        ref = stack_ref[sp];
    }
}

/* 1 if any triangle blocks the ray at 0 < t < t_max (shadow rays: first blocker wins, so the
 * hit children are visited in lane order without sorting). */
REEL_INLINE int any_hit(const SceneGeometry* g, const Ray* r, float t_max, int* overflow) {
    if (g->triangle_count == 0) return 0;
    Hit hit;
    hit.t = t_max;
    hit.prim = -1;
    const BoxRay br = make_box_ray(r);
    int stack_ref[REEL_BVH4_STACK];
    int sp = 0;
    int ref = 0;
    for (;;) {
        if (ref >= 0) {
            __global const Bvh4Node* n = g->nodes + ref;
            const int4 c = vload4(0, n->child);
            const float4 t = bvh4_entry(n, &br, t_max, c);
            if (sp > REEL_BVH4_STACK - 4) {
                *overflow = 1;
            } else {
                stack_ref[sp] = c.w;
                sp += t.w != INFINITY;
                stack_ref[sp] = c.z;
                sp += t.z != INFINITY;
                stack_ref[sp] = c.y;
                sp += t.y != INFINITY;
                stack_ref[sp] = c.x;
                sp += t.x != INFINITY;
            }
        } else {
            int first, count;
            bvh4_leaf_range(g, ref, &first, &count);
            for (int i = first; i < first + count; ++i) {
                const int prim = g->tri_indices[i];
                if (intersect_triangle(r, g->triangles[prim], prim, &hit)) return 1;
            }
        }
        if (sp == 0) return 0;
        ref = stack_ref[--sp];
    }
}

#endif
