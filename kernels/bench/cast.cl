/* Closest-hit queries for primary rays, without shading: what Embree's rtcIntersect1 computes.
 * `reel bench trace` times this against rtcIntersect1 on the same rays to compare traversal
 * like for like (the Whitted kernel's primary rate also pays for shading, the image and the
 * ray counts), and tests check its hits ray by ray (renderer/bench/primary_cast.h).
 *
 * The rays, the traversal and the pixel mapping are whitted.cl's (camera_ray.h, traverse.h,
 * PixelMapping in renderer/trace/scene_upload.h), so the hits are the ones the Whitted kernel shades:
 * - REEL_PIXEL_SPANS (CPU devices): a work-item takes a span of REEL_PIXEL_SPAN pixels of a
 *   row, sets up their rays together in float8 arithmetic and traces them one after another.
 * - otherwise one pixel per work-item, one tile per group; every work-item of the tile sets
 *   up its ray before any traces (see whitted.cl for why).
 *
 * hits[primary_ray_index()] = (triangle index or -1, the hit distance's bits), the order of
 * primary_rays() in renderer/bench/embree_anchor.cpp.
 * *overflow is set if any traversal stack overflowed (impossible within the depth cap). */

#include "../shared/trace_types.h"
#include "../trace/camera_ray.h"
#include "../trace/traverse.h"

__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void cast_primary(
    __global const Triangle* triangles, __global const WideNode* nodes,
    __global const BvhNode* binary_nodes, __global const int* tri_indices, TraceParams params,
    __global int2* hits, __global int* overflow) {
    const SceneGeometry g =
        scene_geometry(triangles, nodes, binary_nodes, tri_indices, params.triangle_count);
    TraversalCounters tc = traversal_counters();
#ifdef REEL_PIXEL_SPANS
    int x0, y;
    const int span = pixel_span(&params, &x0, &y);
    if (span == 0) return;
    for (int j = 0; j < params.samples_y; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            Ray rays[REEL_PIXEL_SPAN];
            camera_ray_span(&params, x0, y, i, j, rays);
            for (int k = 0; k < span; ++k) {
                const Hit hit = closest_hit(&g, &rays[k], INFINITY, &tc);
                hits[primary_ray_index(&params, x0 + k, y, i, j)] = (int2)(hit.prim, as_int(hit.t));
            }
        }
    }
#else
    const int lid = (int)get_local_id(0);
    const int2 pixel = tile_pixel(&params);
    const int x = pixel.x, y = pixel.y;
    const int inside = x < params.width && y < params.height;
    __local Ray rays[REEL_TRACE_WG];
    for (int j = 0; j < params.samples_y; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            rays[lid] = camera_ray(&params, x, y, i, j);
            barrier(CLK_LOCAL_MEM_FENCE);
            if (inside) {
                const Ray r = rays[lid];
                const Hit hit = closest_hit(&g, &r, INFINITY, &tc);
                hits[primary_ray_index(&params, x, y, i, j)] = (int2)(hit.prim, as_int(hit.t));
            }
            barrier(CLK_LOCAL_MEM_FENCE);
        }
    }
#endif
    if (tc.overflow) *overflow = 1; /* every writer stores the same value */
}
