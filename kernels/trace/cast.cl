/* Closest-hit queries for primary rays, without shading: what Embree's rtcIntersect1 computes.
 * `reel bench trace` times this against rtcIntersect1 on the same rays to compare traversal
 * like for like (the Whitted kernel's primary rate also pays for shading, the image and the
 * ray counts), and tests check its hits ray by ray (renderer/primary_cast.h).
 *
 * The rays are the Whitted kernel's, bit for bit (camera_ray.h), and so is the traversal
 * (traverse.h), so the hits are the ones the Whitted kernel shades. The work is split
 * differently: a work-item takes a span of REEL_CAST_SPAN adjacent pixels of a row, sets up
 * their rays together in float8 arithmetic (camera_ray_span) and then traces them one after
 * the other. Set-up is a chain of divisions per ray; shared by eight rays it no longer limits
 * the cast, and no barrier is needed to batch it across work-items. (This suits a CPU
 * device, where the cast is compared with Embree; a GPU would rather have one ray per
 * work-item. The Whitted kernel keeps one pixel per work-item for that reason.)
 *
 * hits[ray] = (triangle index or -1, the hit distance's bits) with ray = (y * width + x) *
 * spp + j * samples_x + i, the order of primary_rays() in renderer/bench/embree_anchor.cpp.
 * The host launches cast_work_items() (renderer/primary_cast.cpp) work-items: one per span,
 * spans in rows. *overflow is set if any traversal stack overflowed (impossible within the
 * depth cap). */

#include "../shared/trace_types.h"
#include "camera_ray.h"
#include "traverse.h"

__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void cast_primary(
    __global const Triangle* triangles, __global const TraversalNode* nodes,
    __global const BvhNode* binary_nodes, __global const int* tri_indices, TraceParams params,
    __global int2* hits, __global int* overflow) {
    const int spans_x = (params.width + REEL_CAST_SPAN - 1) / REEL_CAST_SPAN;
    const int item = (int)get_global_id(0);
    const int y = item / spans_x, x0 = (item % spans_x) * REEL_CAST_SPAN;
    if (y >= params.height) return; /* the launch is rounded up to whole work-groups */
    const int span = min(REEL_CAST_SPAN, params.width - x0);
    const int spp = params.samples_x * params.samples_y;
    const SceneGeometry g =
        scene_geometry(triangles, nodes, binary_nodes, tri_indices, params.triangle_count);
    int overflowed = 0;
    for (int j = 0; j < params.samples_y; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            Ray rays[REEL_CAST_SPAN];
            camera_ray_span(&params, x0, y, i, j, rays);
            for (int k = 0; k < span; ++k) {
                const Hit hit = closest_hit(&g, &rays[k], INFINITY, &overflowed);
                hits[(y * params.width + x0 + k) * spp + j * params.samples_x + i] =
                    (int2)(hit.prim, as_int(hit.t));
            }
        }
    }
    if (overflowed) *overflow = 1; /* every writer stores the same value */
}
