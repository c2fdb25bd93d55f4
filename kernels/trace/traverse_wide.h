#ifndef REEL_TRACE_TRAVERSE_WIDE_H
#define REEL_TRACE_TRAVERSE_WIDE_H
/* Traversal of the 8-wide trace-time tree (kernels/shared/wide_node.h). One node fetch tests
 * eight child boxes with float8 arithmetic (PoCL runs each work-item as scalar code, so this
 * in-ray SIMD is the vectorisation there is). Closest hit: a single hit child is visited
 * directly; several are inserted into the stack far to near, each with its entry distance,
 * and the nearest is visited, so a subtree that starts behind the closest hit so far is
 * popped and dropped without a node fetch. Any hit: hit children are pushed in lane order. */

/* Included by traverse.h, which defines SceneGeometry. */

/* Each wide level consumes at least one binary level, so the tree is at most as deep as the
 * builder's depth cap (64, BuildSettings::max_depth), and a node leaves at most seven hit
 * children on the stack when it takes one: 7 * 65 entries never overflow. */
#define REEL_WIDE_STACK (7 * 65)

/* The ray as the slab tests use it, with each axis' entry plane picked once per ray by the
 * sign of the direction (Williams et al., "An Efficient and Robust Ray-Box Intersection
 * Algorithm", 2005): bounds[near_x] is the plane the ray enters through, bounds[near_x ^ 1]
 * the one it leaves through. Picked once per ray, not per box. */
typedef struct BoxRay {
    float3 org, inv, inv_far; /* inv_far = inv * REEL_SLAB_FAR_SCALE (traverse.h) */
    int near_x, near_y, near_z;
} BoxRay;

REEL_INLINE BoxRay make_box_ray(const Ray* r) {
    BoxRay b;
    b.org = r->org;
    b.inv = r->inv_dir;
    b.inv_far = r->inv_dir * REEL_SLAB_FAR_SCALE;
    b.near_x = r->inv_dir.x < 0.0f ? 1 : 0;
    b.near_y = r->inv_dir.y < 0.0f ? 3 : 2;
    b.near_z = r->inv_dir.z < 0.0f ? 5 : 4;
    return b;
}

/* Entry distances into the node's eight boxes within [0, t_max], INFINITY where the box is
 * missed or the lane is empty (child 0: node 0 is the root, never a child). Near distances are
 * (bound - org) * inv_dir, far distances (bound - org) * (inv_dir * REEL_SLAB_FAR_SCALE). A zero
 * direction component has inv_dir = +-inf, and (bound - org) * inf is NaN only when the origin
 * lies on that slab plane: the compare-selects keep the other operand for a NaN, which is
 * exactly "ignore this axis" (the ray lies in the slab for every t). The lane
 * mask also keeps a NaN ray, for which every slab is ignored, out of empty lanes. *hit gets the
 * lanes hit (-1) straight from the compare: traversal branches on it, and deriving it again from
 * the returned distances would add a select and a compare to the chain node load -> slab test ->
 * next node, which is what a node visit waits on. */
REEL_INLINE float8 wide_entry(__global const WideNode* n, const BoxRay* r, float t_max, int8 c,
                              int8* hit) {
    const float8 near_x = (vload8(0, n->bounds[r->near_x]) - r->org.x) * r->inv.x;
    const float8 near_y = (vload8(0, n->bounds[r->near_y]) - r->org.y) * r->inv.y;
    const float8 near_z = (vload8(0, n->bounds[r->near_z]) - r->org.z) * r->inv.z;
    const float8 far_x = (vload8(0, n->bounds[r->near_x ^ 1]) - r->org.x) * r->inv_far.x;
    const float8 far_y = (vload8(0, n->bounds[r->near_y ^ 1]) - r->org.y) * r->inv_far.y;
    const float8 far_z = (vload8(0, n->bounds[r->near_z ^ 1]) - r->org.z) * r->inv_far.z;
    float8 enter = (float8)(0.0f), leave = (float8)(t_max);
    enter = select(enter, near_x, near_x > enter);
    enter = select(enter, near_y, near_y > enter);
    enter = select(enter, near_z, near_z > enter);
    leave = select(leave, far_x, far_x < leave);
    leave = select(leave, far_y, far_y < leave);
    leave = select(leave, far_z, far_z < leave);
    *hit = (enter <= leave) & (c != 0);
    return select((float8)(INFINITY), enter, *hit);
}

/* Bit k set when lane k of the compare mask `hit` is set. OpenCL C has no movemask: lane k
 * (0 or -1) narrowed to byte k and masked to bit k of that byte, the multiply adds the eight
 * bytes into the top one without carries (the bits are distinct). Five instructions instead
 * of an OR-reduction over the lanes: faster casts (kernels/NOTES.md). */
REEL_INLINE int hit_bits(int8 hit) {
    const ulong bytes = as_ulong(convert_char8(hit));
    return (int)(((bytes & 0x8040201008040201UL) * 0x0101010101010101UL) >> 56);
}

/* Index of the lowest set bit of m != 0 (OpenCL C 1.2 has clz but no ctz). */
REEL_INLINE int lowest_lane(int m) { return 31 - clz(m & -m); }

/* The tri_indices range of the leaf behind link `ref` (< 0), see wide_node.h: in the link
 * itself, or for a big leaf in its binary node. */
REEL_INLINE void wide_leaf_range(const SceneGeometry* g, int ref, int* first, int* count) {
    const int payload = ~ref, low = payload & 15;
    if (low != REEL_WIDE_BIG_LEAF) {
        *first = payload >> 4;
        *count = low + 1;
    } else {
        const BvhNode leaf = g->binary_nodes[payload >> 4];
        *first = leaf.left_or_first;
        *count = leaf.count;
    }
}

/* Closest hit with 0 < t < t_max; hit.prim = -1 on a miss. counters->overflow is set if the
 * stack ever overflowed (traverse.h). */
REEL_INLINE Hit closest_hit(const SceneGeometry* g, const Ray* r, float t_max,
                            TraversalCounters* counters) {
    Hit hit;
    hit.t = t_max;
    hit.b0 = hit.b1 = hit.b2 = 0.0f;
    hit.prim = -1;
    if (g->triangle_count == 0) return hit;
    const BoxRay br = make_box_ray(r);
    int stack_ref[REEL_WIDE_STACK];
    float stack_t[REEL_WIDE_STACK];
    int sp = 0;
    int ref = 0;
    for (;;) {
        if (ref >= 0) {
            __global const WideNode* n = g->nodes + ref;
            const int8 c = vload8(0, n->child);
            int8 lanes;
            REEL_COUNT(counters, node_visits, 1);
            const float8 t = wide_entry(n, &br, hit.t, c, &lanes);
            const int m = hit_bits(lanes);
            if (m != 0) {
                float tt[8];
                int cc[8];
                vstore8(t, 0, tt);
                vstore8(c, 0, cc);
                if ((m & (m - 1)) == 0) {
                    ref = n->child[lowest_lane(m)]; /* a load, not a store-forward from cc */
                    continue;
                }
                if (sp > REEL_WIDE_STACK - 8) {
                    counters->overflow = 1;
                    ref = cc[lowest_lane(m)];
                    continue;
                }
                /* Insert the hit children far to near, so the nearest ends on top. */
                const int base = sp;
                for (int mm = m; mm != 0; mm &= mm - 1) {
                    const int k = lowest_lane(mm);
                    const float tk = tt[k];
                    int j = sp++;
                    while (j > base && stack_t[j - 1] < tk) {
                        stack_t[j] = stack_t[j - 1];
                        stack_ref[j] = stack_ref[j - 1];
                        --j;
                    }
                    stack_t[j] = tk;
                    stack_ref[j] = cc[k];
                }
                ref = stack_ref[--sp];
                continue;
            }
        } else {
            int first, count;
            wide_leaf_range(g, ref, &first, &count);
            REEL_COUNT(counters, triangle_tests, count);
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
REEL_INLINE int any_hit(const SceneGeometry* g, const Ray* r, float t_max,
                        TraversalCounters* counters) {
    if (g->triangle_count == 0) return 0;
    Hit hit;
    hit.t = t_max;
    hit.prim = -1;
    const BoxRay br = make_box_ray(r);
    int stack_ref[REEL_WIDE_STACK];
    int sp = 0;
    int ref = 0;
    for (;;) {
        if (ref >= 0) {
            __global const WideNode* n = g->nodes + ref;
            const int8 c = vload8(0, n->child);
            int8 lanes;
            REEL_COUNT(counters, node_visits, 1);
            wide_entry(n, &br, t_max, c, &lanes);
            int m = hit_bits(lanes);
            if (sp > REEL_WIDE_STACK - 8) {
                counters->overflow = 1;
            } else {
                int cc[8];
                vstore8(c, 0, cc);
                for (; m != 0; m &= m - 1) stack_ref[sp++] = cc[lowest_lane(m)];
            }
        } else {
            int first, count;
            wide_leaf_range(g, ref, &first, &count);
            for (int i = first; i < first + count; ++i) {
                const int prim = g->tri_indices[i];
                REEL_COUNT(counters, triangle_tests, 1);
                if (intersect_triangle(r, g->triangles[prim], prim, &hit)) return 1;
            }
        }
        if (sp == 0) return 0;
        ref = stack_ref[--sp];
    }
}

#endif
