#ifndef REEL_TRACE_OFFSET_RAY_H
#define REEL_TRACE_OFFSET_RAY_H
/* Secondary-ray origins that cannot re-hit the surface they leave, and sit no further off it
 * than the float error of the hit point requires. The hit point is computed from the
 * barycentrics (Waechter and Binder, "A Fast and Robust Method for Avoiding Self-Intersection",
 * Ray Tracing Gems ch. 6, 2019: its error then does not grow with the ray length), and the
 * offset along the geometric normal is sized from a bound on that error, as in pbrt-v4 (Pharr,
 * Jakob, Humphreys, "Physically Based Rendering", 4th ed., section 6.8.6).
 *
 * make_surface() computes p = v0 + (b1 e1 + b2 e2), e1 = v1 - v0, e2 = v2 - v0. Errors in b1
 * and b2 only slide p within the triangle's plane; across it, with u = 2^-24, component i of p
 * is off by at most u |p_i| (the rounding of the last addition) plus about 4u (|b1 e1_i| +
 * |b2 e2_i|) (the edges and their products). The watertight test (intersect.h) works with
 * vertices relative to the ray origin, so none of its errors scales with |p| either: it gets
 * the sign of t right for the ray's own triangle once the origin is a small multiple of
 * u * (triangle size) off the plane. Hence the offset distance
 *     d = REEL_OFFSET_ABS_REL * (|n| . |p|) + REEL_OFFSET_SIZE_REL * size,
 * size being the largest side of the triangle's bounding box: the first term is what matters
 * far from the origin (about one ULP of p), the second near it.
 *
 * This replaces the chapter's fixed offsets (256 ULPs of each coordinate, a float offset near
 * the origin), which are sized for b0 v0 + b1 v1 + b2 v2 (off by ULPs of the vertex
 * coordinates, not of p) on geometry of unit scale. At 1e6 those 256 ULPs are 16 units: they
 * lifted shadow rays visibly off a 1 km scene there (tests/hard_cases: 1.4% of its pixels
 * moved along shadow edges; d is about 0.2 units there). Near the origin both offset by about
 * 1/65536 of a unit-sized triangle. */

#include "../shared/primitive.h"

/* 2u: twice the rounding bound u |p_i|, a margin for evaluating d and n in float. */
#define REEL_OFFSET_ABS_REL (1.0f / 8388608.0f)
/* 256u (the chapter's float_scale, 1/65536, taken relative to the triangle's size rather than
 * to unit coordinates). Measured on builtin:slivers (tests/hard_cases): u lets self-shadowing
 * through, 16u does not; 256u keeps a factor 16 over that. */
#define REEL_OFFSET_SIZE_REL (1.0f / 65536.0f)

/* The distance secondary rays start off the plane of a triangle with vertices v0, v1, v2, hit
 * at p; n: its unit geometric normal (either side). */
REEL_INLINE float offset_distance(float3 p, float3 n, float3 v0, float3 v1, float3 v2) {
    const float3 size3 = fmax(fmax(v0, v1), v2) - fmin(fmin(v0, v1), v2);
    const float size = fmax(fmax(size3.x, size3.y), size3.z);
    return REEL_OFFSET_ABS_REL * dot(fabs(n), fabs(p)) + REEL_OFFSET_SIZE_REL * size;
}

/* p moved d along the unit normal n (on the side the new ray leaves towards). p + d n rounds
 * to nearest, which can take back part of a small offset in any component; one more ULP
 * towards n's side per component (the chapter's integer ULP step, pbrt-v4's NextFloatUp/Down)
 * puts each component at or beyond the exact p_i + d n_i, so the origin is at least d further
 * along n than p, and at least d minus p's error off the triangle's plane. */
REEL_INLINE float3 offset_ray(float3 p, float3 n, float d) {
    const float3 q = p + d * n;
    const float3 away = (float3)(n.x > 0.0f ? INFINITY : (n.x < 0.0f ? -INFINITY : q.x),
                                 n.y > 0.0f ? INFINITY : (n.y < 0.0f ? -INFINITY : q.y),
                                 n.z > 0.0f ? INFINITY : (n.z < 0.0f ? -INFINITY : q.z));
    return nextafter(q, away);
}

#endif
