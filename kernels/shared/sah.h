#ifndef REEL_SHARED_SAH_H
#define REEL_SHARED_SAH_H
/* The split decision of one node from its merged bins: the binned SAH of Sopin et al. over
 * all three axes, the leaf test, and the fallbacks for degenerate nodes. The device builder
 * and the binned-cpu builder both call choose_split(), so they decide alike by construction.
 *
 * Cost model (DESIGN.md): C = K_T + K_I * (A_L/A_P * N_L + A_R/A_P * N_R), leaf cost K_I * N.
 * Compared multiplied through by A_P, so a zero-area node needs no division. Areas are
 * taken of boxes scaled by 1 / (largest parent extent): products stay near 1 whether the
 * scene is 1e-7 or 1e7 units across, where raw float areas would underflow or overflow. */

#include "bin.h"
#include "bin_mapping.h"
#include "build_params.h"
#include "build_types.h"

/* On the device the three products in float4 lanes (x*y, y*z, z*x), then added in the
 * scalar form's order: the same bits, a third of the instructions (the sweeps of
 * choose_split() take one per bin and axis, a fifth of the small stage's time). */
REEL_INLINE float scaled_half_area(Aabb b, float inv_extent) {
#ifdef REEL_OPENCL_C
    const f32x4 e = (b.hi - b.lo) * inv_extent;
    const f32x4 products = e * e.yzxw;
    return products.x + products.y + products.z;
#else
    const float dx = (b.hi.x - b.lo.x) * inv_extent;
    const float dy = (b.hi.y - b.lo.y) * inv_extent;
    const float dz = (b.hi.z - b.lo.z) * inv_extent;
    return dx * dy + dy * dz + dz * dx;
#endif
}

REEL_INLINE float inverse_largest_extent(Aabb b) {
    const float extent = fmax(fmax(b.hi.x - b.lo.x, b.hi.y - b.lo.y), b.hi.z - b.lo.z);
    if (!(extent > 0.0f)) return 0.0f;
    const float inv = 1.0f / extent;
    return inv < 3.0e38f ? inv : 0.0f;
}

/* The node's box: every triangle lies in exactly one bin of axis 0. */
REEL_INLINE Aabb bins_total_box(REEL_BINS_SPACE const Bin* bins, i32 nbins) {
    Aabb box = aabb_empty();
    for (i32 b = 0; b < nbins; ++b) box = aabb_union(box, bins[b].box);
    return box;
}

/* bins: 3 * nb merged bins, axis-major (nb = bins_for_count()). Ties go to the lower axis,
 * then the lower split position (strict <), so host and device pick the same split. The
 * caller gathers an SAH split's child centroid bounds as it partitions (bins keep none). */
REEL_INLINE SplitDecision choose_split(REEL_BINS_SPACE const Bin* bins, i32 nb, IdRange ids,
                                       Aabb node_box, Aabb centroids, i32 count, i32 depth,
                                       BuildParams p) {
    SplitDecision d;
    d.mode = REEL_SPLIT_LEAF;
    d.axis = 0;
    d.position = 0;
    d.pad0 = 0;
    /* The depth cap: a node at max_depth - 1 is a leaf of whatever it holds, so traversal
     * with a stack of max_depth entries never overflows (documented in bvh/README.md). */
    if (count <= p.leaf_size || depth >= p.max_depth - 1) return d;

    const float inv = inverse_largest_extent(node_box);
    float best_sum = INFINITY;
    i32 best_axis = -1, best_pos = 0;
    for (i32 axis = 0; axis < 3; ++axis) {
        const float scale =
            bin_scale(f32x4_axis(centroids.lo, axis), f32x4_axis(centroids.hi, axis), nb);
        if (!bin_axis_valid(scale)) continue;
        float right_area[REEL_SETTINGS_BINS_LIMIT];
        i32 right_count[REEL_SETTINGS_BINS_LIMIT];
        Aabb acc = aabb_empty();
        i32 n = 0;
        for (i32 s = nb - 1; s >= 1; --s) {
            acc = aabb_union(acc, bins[axis * nb + s].box);
            n += bins[axis * nb + s].count;
            right_count[s] = n;
            right_area[s] = n > 0 ? scaled_half_area(acc, inv) : 0.0f;
        }
        acc = aabb_empty();
        n = 0;
        for (i32 s = 1; s < nb; ++s) {
            acc = aabb_union(acc, bins[axis * nb + s - 1].box);
            n += bins[axis * nb + s - 1].count;
            if (n == 0 || right_count[s] == 0) continue;
            const float sum =
                scaled_half_area(acc, inv) * (float)n + right_area[s] * (float)right_count[s];
            if (sum < best_sum) {
                best_sum = sum;
                best_axis = axis;
                best_pos = s;
            }
        }
    }

    const float parent_area = scaled_half_area(node_box, inv);
    if (best_axis >= 0) {
        const float split_cost = p.k_traversal * parent_area + p.k_intersect * best_sum;
        const float leaf_cost = p.k_intersect * (float)count * parent_area;
        if (split_cost < leaf_cost || count > p.max_leaf_size) {
            d.mode = REEL_SPLIT_SAH;
            d.axis = best_axis;
            d.position = best_pos;
        }
    } else if (count > p.max_leaf_size) {
        /* All centroids coincide (no axis can be binned): split the triangle ids in half by
         * value. Ids are distinct, so both sides are non-empty, the id range halves each
         * level, and the result does not depend on the order of the index array. */
        d.mode = REEL_SPLIT_INDEX;
        d.position = ids.id_lo + (ids.id_hi - ids.id_lo) / 2;
    }
    return d;
}

/* Which side a triangle goes to under decision d (mode SAH or INDEX). */
REEL_INLINE i32 goes_left(SplitDecision d, f32x4 centroid, i32 id, float lo, float scale,
                          i32 nbins) {
    if (d.mode == REEL_SPLIT_INDEX) return id <= d.position;
    return bin_index(f32x4_axis(centroid, d.axis), lo, scale, nbins) < d.position;
}

#endif
