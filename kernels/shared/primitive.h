#ifndef REEL_SHARED_PRIMITIVE_H
#define REEL_SHARED_PRIMITIVE_H
/* What the builder knows of a triangle: its bounding box. The centroid used for binning is
 * the box centre, as in Wald's binned SAH and Embree's PrimRef; keeping it implicit halves
 * the bytes each binning pass reads. */

#include "cl_compat.h"

/* One triangle of the frame's soup: three vertices, w unused (16-byte loads). */
typedef struct Triangle {
    f32x4 v0, v1, v2;
} Triangle;

/* An axis-aligned box in two float4 (w unused). */
typedef struct Aabb {
    f32x4 lo, hi;
} Aabb;

REEL_STATIC_ASSERT(sizeof(Triangle) == 48, triangle_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(Aabb) == 32, aabb_is_32_bytes);

#endif
