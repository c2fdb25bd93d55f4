#ifndef REEL_TRACE_TRAVERSE_BINARY_H
#define REEL_TRACE_TRAVERSE_BINARY_H
/* Traversal of the builder's binary tree as built (kernels/shared/bvh_node.h), selected by
 * REEL_TRAVERSAL_BINARY: the reference for the 8-wide trace-time layout (traverse_wide.h),
 * which `reel bench trace --traversal binary` and the tests compare against. A private stack
 * of REEL_TRAVERSAL_STACK entries, near child first (both children's boxes are tested and the
 * one with the smaller entry distance is visited first; the other is pushed with its entry
 * distance so that it can be skipped when a closer hit has been found meanwhile), and an
 * any-hit variant that returns at the first blocker (shadow rays). */

/* Included by traverse.h, which defines SceneGeometry. */

/* Entry distance of the ray into the node's box within [0, t_max], or INFINITY on a miss.
 * Zero direction components have inv_dir = +-inf; (bound - org) * inf is NaN only when the
 * origin lies on that slab plane, and the slab bound is picked by the sign of inv_dir so that
 * such a NaN stands for an unbounded near (or far) distance: the comparisons below are false
 * for a NaN, which is exactly "ignore this axis" (the ray lies in the slab for every t). */
REEL_INLINE float slab_entry(const Ray* r, BvhNode n, float t_max) {
    const float3 lo = (float3)(n.min_x, n.min_y, n.min_z) - r->org;
    const float3 hi = (float3)(n.max_x, n.max_y, n.max_z) - r->org;
    const float3 inv = r->inv_dir;
    const float3 inv_far = inv * REEL_SLAB_FAR_SCALE;
    const float3 t_lo = lo * inv, t_hi = hi * inv, f_lo = lo * inv_far, f_hi = hi * inv_far;
    const float3 t_near = (float3)(inv.x < 0.0f ? t_hi.x : t_lo.x, inv.y < 0.0f ? t_hi.y : t_lo.y,
                                   inv.z < 0.0f ? t_hi.z : t_lo.z);
    const float3 t_far = (float3)(inv.x < 0.0f ? f_lo.x : f_hi.x, inv.y < 0.0f ? f_lo.y : f_hi.y,
                                  inv.z < 0.0f ? f_lo.z : f_hi.z);
    /* a > b ? a : b ignores a NaN in a, like fmax, and is one maxss on x86. */
    float enter = 0.0f, leave = t_max;
    enter = t_near.x > enter ? t_near.x : enter;
    enter = t_near.y > enter ? t_near.y : enter;
    enter = t_near.z > enter ? t_near.z : enter;
    leave = t_far.x < leave ? t_far.x : leave;
    leave = t_far.y < leave ? t_far.y : leave;
    leave = t_far.z < leave ? t_far.z : leave;
    return enter <= leave ? enter : INFINITY;
}

/* Closest hit with 0 < t < t_max; hit.prim = -1 on a miss. *overflow is set if the stack ever
 * overflowed (impossible for trees within the depth cap; reported, never silent). */
REEL_INLINE Hit closest_hit(const SceneGeometry* g, const Ray* r, float t_max, int* overflow) {
    Hit hit;
    hit.t = t_max;
    hit.b0 = hit.b1 = hit.b2 = 0.0f;
    hit.prim = -1;
    if (g->triangle_count == 0) return hit;
    int stack_node[REEL_TRAVERSAL_STACK];
    float stack_t[REEL_TRAVERSAL_STACK];
    int sp = 0;
    int node = 0;
    if (slab_entry(r, g->nodes[0], hit.t) == INFINITY) return hit;
    for (;;) {
        const BvhNode n = g->nodes[node];
        if (n.count > 0) {
            for (int i = 0; i < n.count; ++i) {
                const int prim = g->tri_indices[n.left_or_first + i];
                intersect_triangle(r, g->triangles[prim], prim, &hit);
            }
        } else {
            const int left = n.left_or_first;
            float t_left = slab_entry(r, g->nodes[left], hit.t);
            float t_right = slab_entry(r, g->nodes[left + 1], hit.t);
            int near_node = left, far_node = left + 1;
            if (t_right < t_left) {
                const float t = t_left;
                t_left = t_right;
                t_right = t;
                near_node = left + 1;
                far_node = left;
            }
            if (t_left != INFINITY) {
                if (t_right != INFINITY) {
                    if (sp == REEL_TRAVERSAL_STACK) {
                        *overflow = 1;
                    } else {
                        stack_node[sp] = far_node;
                        stack_t[sp] = t_right;
                        ++sp;
                    }
                }
                node = near_node;
                continue;
            }
        }
        /* Pop the next subtree that may still hold a closer hit. */
        for (;;) {
            if (sp == 0) return hit;
            --sp;
            if (stack_t[sp] <= hit.t) break;
        }
        node = stack_node[sp];
    }
}

/* 1 if any triangle blocks the ray at 0 < t < t_max (shadow rays: first blocker wins). */
REEL_INLINE int any_hit(const SceneGeometry* g, const Ray* r, float t_max, int* overflow) {
    if (g->triangle_count == 0) return 0;
    Hit hit;
    hit.t = t_max;
    hit.prim = -1;
    int stack_node[REEL_TRAVERSAL_STACK];
    int sp = 0;
    int node = 0;
    if (slab_entry(r, g->nodes[0], t_max) == INFINITY) return 0;
    for (;;) {
        const BvhNode n = g->nodes[node];
        if (n.count > 0) {
            for (int i = 0; i < n.count; ++i) {
                const int prim = g->tri_indices[n.left_or_first + i];
                if (intersect_triangle(r, g->triangles[prim], prim, &hit)) return 1;
            }
        } else {
            const int left = n.left_or_first;
            const float t_left = slab_entry(r, g->nodes[left], t_max);
            const float t_right = slab_entry(r, g->nodes[left + 1], t_max);
            const int near_first = t_left <= t_right;
            const int near_node = near_first ? left : left + 1;
            const float t_near = near_first ? t_left : t_right;
            const float t_far = near_first ? t_right : t_left;
            if (t_near != INFINITY) {
                if (t_far != INFINITY) {
                    if (sp == REEL_TRAVERSAL_STACK) {
                        *overflow = 1;
                    } else {
                        stack_node[sp++] = near_first ? left + 1 : left;
                    }
                }
                node = near_node;
                continue;
            }
        }
        if (sp == 0) return 0;
        node = stack_node[--sp];
    }
}

#endif
