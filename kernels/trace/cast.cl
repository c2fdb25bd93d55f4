/* Closest-hit queries for primary rays, without shading: what Embree's rtcIntersect1 computes.
 * `reel bench trace` times this against rtcIntersect1 on the same rays to compare traversal
 * like for like (the Whitted kernel's primary rate also pays for shading, the image and the
 * ray counts), and tests check its hits ray by ray (renderer/primary_cast.h).
 *
 * The rays, the tiling and the two phases per sample are whitted.cl's: one work-item per
 * pixel, one 8 x 8 tile per work-group, every work-item of the tile sets up its ray before
 * any traces (see whitted.cl for why), camera_ray() for the rays and traverse.h for the
 * traversal, so the hits are the ones the Whitted kernel shades.
 *
 * hits[ray] = (triangle index or -1, the hit distance's bits) with ray = (y * width + x) *
 * spp + j * samples_x + i, the order of primary_rays() in renderer/bench/embree_anchor.cpp.
 * *overflow is set if any traversal stack overflowed (impossible within the depth cap). */

#include "../shared/trace_types.h"
#include "camera_ray.h"
#include "traverse.h"

__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void cast_primary(
    __global const Triangle* triangles, __global const TraversalNode* nodes,
    __global const BvhNode* binary_nodes, __global const int* tri_indices, TraceParams params,
    __global int2* hits, __global int* overflow) {
    const int lid = (int)get_local_id(0);
    const int2 pixel = tile_pixel(&params);
    const int x = pixel.x, y = pixel.y;
    const int inside = x < params.width && y < params.height;
    const int spp = params.samples_x * params.samples_y;
    __local Ray rays[REEL_TRACE_WG];
    int overflowed = 0;
    for (int j = 0; j < params.samples_y; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            rays[lid] = camera_ray(&params, x, y, i, j);
            barrier(CLK_LOCAL_MEM_FENCE);
            if (inside) {
                const SceneGeometry g = scene_geometry(triangles, nodes, binary_nodes, tri_indices,
                                                       params.triangle_count);
                const Ray r = rays[lid];
                const Hit hit = closest_hit(&g, &r, INFINITY, &overflowed);
                hits[(y * params.width + x) * spp + j * params.samples_x + i] =
                    (int2)(hit.prim, as_int(hit.t));
            }
            barrier(CLK_LOCAL_MEM_FENCE);
        }
    }
    if (overflowed) *overflow = 1; /* every writer stores the same value */
}
