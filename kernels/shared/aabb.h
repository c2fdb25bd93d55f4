#ifndef REEL_SHARED_AABB_H
#define REEL_SHARED_AABB_H
/* Scalar box helpers used identically by the host builders and the kernels. */

#include "primitive.h"

/* x + 0.0f turns -0.0f into +0.0f (round to nearest) and changes nothing else. min/max of
 * +0 and -0 may return either, so canonical zeros keep every reduction order-independent
 * and device boxes bit-identical to host boxes. */
REEL_INLINE float canonical_zero(float x) { return x + 0.0f; }

/* The triangle's box. Only finite triangles are ever built (the builders reject NaN and inf
 * first), and for them the device's float4 compare-and-selects (f32x4_min below) give what
 * the host's fmin/fmax give. */
#ifdef REEL_OPENCL_C
REEL_INLINE f32x4 f32x4_min(f32x4 a, f32x4 b) { return a < b ? a : b; }
REEL_INLINE f32x4 f32x4_max(f32x4 a, f32x4 b) { return a > b ? a : b; }

/* w is zeroed by a select, not by assigning .w afterwards: that lets the optimizer make the
 * unused w lane of the canonical_zero() constant undefined, so the store first writes an
 * undefined lane; and not by building the vector from .xyz, whose float3 widening Oclgrind
 * 21.10 cannot follow (kernels/NOTES.md). */
REEL_INLINE Aabb triangle_bounds(Triangle t) {
    const int4 w_lane = (int4)(0, 0, 0, -1);
    Aabb b;
    b.lo = select(f32x4_min(f32x4_min(t.v0, t.v1), t.v2) + (f32x4)(0.0f), (f32x4)(0.0f),
                  w_lane); /* canonical_zero() */
    b.hi = select(f32x4_max(f32x4_max(t.v0, t.v1), t.v2) + (f32x4)(0.0f), (f32x4)(0.0f), w_lane);
    return b;
}
#else
REEL_INLINE Aabb triangle_bounds(Triangle t) {
    Aabb b;
    b.lo.x = canonical_zero(fmin(fmin(t.v0.x, t.v1.x), t.v2.x));
    b.lo.y = canonical_zero(fmin(fmin(t.v0.y, t.v1.y), t.v2.y));
    b.lo.z = canonical_zero(fmin(fmin(t.v0.z, t.v1.z), t.v2.z));
    b.hi.x = canonical_zero(fmax(fmax(t.v0.x, t.v1.x), t.v2.x));
    b.hi.y = canonical_zero(fmax(fmax(t.v0.y, t.v1.y), t.v2.y));
    b.hi.z = canonical_zero(fmax(fmax(t.v0.z, t.v1.z), t.v2.z));
    b.lo.w = 0.0f;
    b.hi.w = 0.0f;
    return b;
}
#endif

/* The box centre, halved before adding so that boxes near FLT_MAX do not overflow; zero
 * made canonical like the box (halving a tiny negative number can give -0). On the device in
 * float4 lanes, the same operations per lane (a box's w lanes are 0, so is the centre's):
 * PoCL split the per-component form into a scalar x and a shuffled yz, ten instructions where
 * four do, and every binning and partition loop computes it once per triangle. */
#ifdef REEL_OPENCL_C
REEL_INLINE f32x4 aabb_centroid(Aabb b) { return b.lo * 0.5f + b.hi * 0.5f + (f32x4)(0.0f); }
#else
REEL_INLINE f32x4 aabb_centroid(Aabb b) {
    f32x4 c;
    c.x = canonical_zero(b.lo.x * 0.5f + b.hi.x * 0.5f);
    c.y = canonical_zero(b.lo.y * 0.5f + b.hi.y * 0.5f);
    c.z = canonical_zero(b.lo.z * 0.5f + b.hi.z * 0.5f);
    c.w = 0.0f;
    return c;
}
#endif

REEL_INLINE Aabb aabb_empty(void) {
    Aabb b;
    b.lo.x = b.lo.y = b.lo.z = INFINITY;
    b.hi.x = b.hi.y = b.hi.z = -INFINITY;
    b.lo.w = b.hi.w = 0.0f;
    return b;
}

/* Unions are the builder's inner loop. On the device they are float4 compare-and-selects,
 * which compile to one min/max instruction per side: fmin()'s rule for NaN operands costs two
 * more on x86 (PoCL), and NaN is rejected up front. The host takes fmin/fmax per component.
 * With no NaN and zeros canonical, both give the same bits whatever the operand order. */
#ifdef REEL_OPENCL_C
REEL_INLINE Aabb aabb_union(Aabb a, Aabb b) {
    Aabb r;
    r.lo = f32x4_min(a.lo, b.lo);
    r.hi = f32x4_max(a.hi, b.hi);
    return r;
}

REEL_INLINE Aabb aabb_grow_point(Aabb a, f32x4 p) {
    Aabb r;
    r.lo = f32x4_min(a.lo, p);
    r.hi = f32x4_max(a.hi, p);
    return r;
}
#else
REEL_INLINE Aabb aabb_union(Aabb a, Aabb b) {
    Aabb r;
    r.lo = {fmin(a.lo.x, b.lo.x), fmin(a.lo.y, b.lo.y), fmin(a.lo.z, b.lo.z), 0.0f};
    r.hi = {fmax(a.hi.x, b.hi.x), fmax(a.hi.y, b.hi.y), fmax(a.hi.z, b.hi.z), 0.0f};
    return r;
}

REEL_INLINE Aabb aabb_grow_point(Aabb a, f32x4 p) {
    Aabb r;
    r.lo = {fmin(a.lo.x, p.x), fmin(a.lo.y, p.y), fmin(a.lo.z, p.z), 0.0f};
    r.hi = {fmax(a.hi.x, p.x), fmax(a.hi.y, p.y), fmax(a.hi.z, p.z), 0.0f};
    return r;
}
#endif

REEL_INLINE i32 triangle_is_finite(Triangle t) {
    return isfinite(t.v0.x) && isfinite(t.v0.y) && isfinite(t.v0.z) && isfinite(t.v1.x) &&
           isfinite(t.v1.y) && isfinite(t.v1.z) && isfinite(t.v2.x) && isfinite(t.v2.y) &&
           isfinite(t.v2.z);
}

#endif
