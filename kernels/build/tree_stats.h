/* The tree statistics of stats.csv (bvh/tree_stats.h) over a built tree, on the device, so
 * that a frame reads back a few numbers instead of its whole node array (at 1M triangles
 * 18 MB a frame, over PCIe on a GPU). A program of its own, since it needs cl_khr_fp64:
 * areas and the SAH sum are taken in double from the float boxes, as the host does, where
 * extents near FLT_MAX or below 1e-19 would overflow or underflow a float product.
 *
 * Every group sums a contiguous slice of the nodes, every work-item a contiguous part of
 * it, and work-item 0 adds the parts in order: a fixed order, so the same tree gives the same
 * bits. (Not the host's bits: tree_stats() sums in depth-first order, so sah_cost may differ
 * in its last digits.) The host adds the groups' partials in group order. */
#ifndef REEL_KERNEL_TREE_STATS_H
#define REEL_KERNEL_TREE_STATS_H

#pragma OPENCL EXTENSION cl_khr_fp64 : enable

#include "../shared/bvh_node.h"
#include "group_loop.h"

REEL_INLINE double node_area(BvhNode n) {
    const double dx = (double)n.max_x - (double)n.min_x;
    const double dy = (double)n.max_y - (double)n.min_y;
    const double dz = (double)n.max_z - (double)n.min_z;
    return 2.0 * (dx * dy + dy * dz + dz * dx);
}

/* One group's slice: sah and counts hold one value per work-item. */
REEL_INLINE void tree_stats_group(const int node_count, const int per_group,
                                  __global const BvhNode* nodes, const float k_traversal,
                                  const float k_intersect, __global double* sah_partials,
                                  __global int4* count_partials, __local double* sah,
                                  __local int4* counts) {
    const int g = (int)get_group_id(0), lid = (int)get_local_id(0);
    const int begin = min(node_count, g * per_group), end = min(node_count, begin + per_group);
    const double root_area = node_area(nodes[0]);
    const int flat = !(root_area > 0.0); /* every triangle on one point: ratios taken as 1 */
    double s = 0.0;
    int4 c = (int4)(0, 0, 0, 0);
    GROUP_LOOP_BEGIN(i, begin, end)
        const BvhNode n = nodes[i];
        const double ratio = flat ? 1.0 : node_area(n) / root_area;
        if (n.count > 0) {
            s += (double)k_intersect * (double)n.count * ratio;
            c.x += 1;
            c.y += n.count;
            c.z = max(c.z, n.count);
        } else {
            s += (double)k_traversal * ratio;
        }
    GROUP_LOOP_END
    sah[lid] = s;
    counts[lid] = c;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid == 0) {
        double total = 0.0;
        int4 all = (int4)(0, 0, 0, 0);
        for (int w = 0; w < (int)get_local_size(0); ++w) {
            total += sah[w];
            all.x += counts[w].x;
            all.y += counts[w].y;
            all.z = max(all.z, counts[w].z);
        }
        sah_partials[g] = total;
        count_partials[g] = all;
    }
}

#endif
