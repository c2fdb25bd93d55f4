/* The tree statistics program (tree_stats.h): its own program, since it needs cl_khr_fp64.
 * Switches: REEL_WG_STATS (its work-group size), REEL_STRIDED_LOOPS. */
#include "tree_stats.h"

__kernel __attribute__((reqd_work_group_size(REEL_WG_STATS, 1, 1))) void tree_stats(
    const int node_count, const int per_group, __global const BvhNode* nodes,
    const float k_traversal, const float k_intersect, __global double* sah_partials,
    __global int4* count_partials) {
    __local double sah[REEL_WG_STATS];
    __local int4 counts[REEL_WG_STATS]; /* leaves, triangles, largest leaf */
    tree_stats_group(node_count, per_group, nodes, k_traversal, k_intersect, sah_partials,
                     count_partials, sah, counts);
}
