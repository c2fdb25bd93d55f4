#ifndef REEL_TRACE_CAMERA_RAY_H
#define REEL_TRACE_CAMERA_RAY_H
/* The primary ray through the centre of cell (i, j) of the samples_x x samples_y stratified
 * grid of pixel (x, y) (DESIGN.md "Rendering (Whitted)"): the pinhole camera of TraceParams,
 * row 0 at the top. whitted.cl and cast.cl share it, so both trace the same rays bit for
 * bit; renderer/bench/embree_anchor.cpp (primary_rays) computes them the same way on the
 * host for Embree. tile_pixel() is the pixel each work-item of both kernels takes. */

#include "../shared/trace_types.h"
#include "intersect.h"

/* The pixel of this work-item: one REEL_TRACE_TILE^2 tile per work-group, tiles in rows. It
 * may lie past the image's right or bottom edge (partial tiles). */
REEL_INLINE int2 tile_pixel(const TraceParams* p) {
    const int lid = (int)get_local_id(0), group = (int)get_group_id(0);
    return (int2)((group % p->tiles_x) * REEL_TRACE_TILE + lid % REEL_TRACE_TILE,
                  (group / p->tiles_x) * REEL_TRACE_TILE + lid / REEL_TRACE_TILE);
}

REEL_INLINE Ray camera_ray(const TraceParams* p, int x, int y, int i, int j) {
    const float3 eye = (float3)(p->eye_x, p->eye_y, p->eye_z);
    const float3 forward = (float3)(p->forward_x, p->forward_y, p->forward_z);
    const float3 right = (float3)(p->right_x, p->right_y, p->right_z);
    const float3 up = (float3)(p->up_x, p->up_y, p->up_z);
    /* x and y side by side: one vector division where the scalar form has two (the same
     * correctly rounded quotients lane by lane). */
    const float2 cell = (float2)((float)i + 0.5f, (float)j + 0.5f) /
                        (float2)((float)p->samples_x, (float)p->samples_y);
    const float2 pos = (float2)((float)x, (float)y) + cell;
    const float2 s = 2.0f * pos / (float2)((float)p->width, (float)p->height);
    const float sx = s.x - 1.0f, sy = 1.0f - s.y;
    return make_ray(eye, normalize(forward + sx * right + sy * up));
}

#endif
