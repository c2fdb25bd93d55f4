#ifndef REEL_TRACE_OFFSET_RAY_H
#define REEL_TRACE_OFFSET_RAY_H
/* Secondary-ray origins that cannot re-hit the surface they leave: Waechter and Binder,
 * "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems, ch. 6, 2019.
 *
 * The hit point is computed from the barycentrics (its error then does not grow with the ray
 * length, section 6.2.2) and moved along the geometric normal by an integer number of ULPs per
 * component (int_scale * n), which scales with the magnitude of each coordinate. Near the
 * origin, where ULPs become tiny, a float offset (float_scale * n) is used instead.
 *
 * The chapter's constants (origin 1/32, float_scale 1/65536, int_scale 256) assume geometry of
 * unit scale: the absolute error of a barycentric hit point is a few ULPs of the triangle's
 * largest vertex coordinate, not of the hit point itself. At 1e6 a component that cancels to
 * near zero would get far too small a float offset (acne), at 1e-3 a needlessly large one. So
 * origin and float_scale are multiplied by `extent`, the triangle's largest |vertex
 * coordinate| (extent = 1 gives the chapter's values): the float fallback then exceeds the
 * hit point's error at every scale, and the integer offset above the threshold does too
 * (there |p| >= extent/32, so 256 ULPs of p are at least 8 ULPs of extent). */

#include "../shared/primitive.h"

#define REEL_OFFSET_ORIGIN (1.0f / 32.0f)
#define REEL_OFFSET_FLOAT_SCALE (1.0f / 65536.0f)
#define REEL_OFFSET_INT_SCALE 256.0f

REEL_INLINE float triangle_extent(Triangle t) {
    const float3 m = fmax(fmax(fabs(t.v0.xyz), fabs(t.v1.xyz)), fabs(t.v2.xyz));
    return fmax(fmax(m.x, m.y), m.z);
}

/* p: the hit point; n: the unit geometric normal on the side the new ray leaves towards;
 * extent: triangle_extent() of the hit triangle. */
REEL_INLINE float3 offset_ray(float3 p, float3 n, float extent) {
    const int3 of_i = convert_int3(REEL_OFFSET_INT_SCALE * n);
    const float3 p_i = (float3)(as_float(as_int(p.x) + (p.x < 0.0f ? -of_i.x : of_i.x)),
                                as_float(as_int(p.y) + (p.y < 0.0f ? -of_i.y : of_i.y)),
                                as_float(as_int(p.z) + (p.z < 0.0f ? -of_i.z : of_i.z)));
    const float origin = REEL_OFFSET_ORIGIN * extent;
    const float3 p_f = p + (REEL_OFFSET_FLOAT_SCALE * extent) * n;
    return (float3)(fabs(p.x) < origin ? p_f.x : p_i.x, fabs(p.y) < origin ? p_f.y : p_i.y,
                    fabs(p.z) < origin ? p_f.z : p_i.z);
}

#endif
