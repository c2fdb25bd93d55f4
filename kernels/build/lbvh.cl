/* The Morton-order device builder ("lbvh", bvh/lbvh_builder.h), as one program: its kernels in
 * launch order, each a thin entry point into the stage header that holds its work. The host
 * binds every argument through bvh/lbvh_builder.cpp, in the order written here.
 *
 *   bounds.h               per-triangle boxes and ids, root box and centroid bounds
 *   lbvh/morton.h          a 30-bit code per triangle, paired with its id
 *   lbvh/radix_sort.h      the pairs sorted, four passes
 *   lbvh/hierarchy.h       the hierarchy top-down, one level at a time
 *   lbvh/summarize.h       boxes and SAH leaf decisions bottom-up, one level at a time
 *   lbvh/emit.h            the kept nodes as BvhNodes, depth-first
 *
 * Every launch has REEL_LBVH_GROUPS groups of REEL_WG_LBVH work-items, whatever its work, so
 * that counts the device computed size nothing on the host and no level waits for the host.
 * Compile-time switches (bvh/lbvh_builder.cpp):
 *   REEL_WG_LBVH        work-group size of every launch
 *   REEL_STRIDED_LOOPS  (GPUs) bounds.h's work-items stride over a share */
#ifndef REEL_WG_LBVH
#error "lbvh.cl needs REEL_WG_LBVH (bvh/lbvh_builder.cpp)"
#endif

#include "bounds.h"
#include "lbvh/emit.h"
#include "lbvh/hierarchy.h"
#include "lbvh/morton.h"
#include "lbvh/radix_sort.h"
#include "lbvh/summarize.h"

#define REEL_GROUP_SIZE(n) __attribute__((reqd_work_group_size(n, 1, 1)))

/* Step 0, as the paper's builder takes it (bounds.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void prim_bounds(__global const Triangle* triangles,
                                                        const int n, const int per_group,
                                                        __global Aabb* boxes, __global int* indices,
                                                        __global Bounds6* partials,
                                                        __global int* first_bad) {
    __local Bounds6 scratch[REEL_WG_LBVH];
    prim_bounds_group(triangles, n, per_group, boxes, indices, partials, first_bad, scratch);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void reduce_bounds(__global const Bounds6* partials,
                                                          const int count, __global Aabb* root_box,
                                                          __global Aabb* root_centroids) {
    __local Bounds6 scratch[REEL_WG_LBVH];
    reduce_bounds_group(partials, count, root_box, root_centroids, scratch);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void morton_codes(const int n, __global const Aabb* boxes,
                                                         __global const Aabb* root_centroids,
                                                         __global ulong* pairs) {
    morton_codes_item(n, boxes, root_centroids, pairs);
}

/* Per pass of the sort (radix_sort.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void radix_count(const int n, __global const ulong* pairs,
                                                        const int shift, __global int* counts) {
    radix_count_item(n, pairs, shift, counts);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void radix_offsets(__global int* counts, const int items) {
    radix_offsets_item(counts, items);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void radix_scatter(
    const int n, __global const ulong* pairs_in, const int shift, __global const int* offsets,
    __global ulong* pairs_out, const int last, __global int* ids_out) {
    radix_scatter_item(n, pairs_in, shift, offsets, pairs_out, last, ids_out);
}

/* The hierarchy, per level top-down (hierarchy.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void lbvh_root(const int n, __global LbvhNode* nodes,
                                                      __global LbvhLevel* levels) {
    lbvh_root_item(n, nodes, levels);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void level_count(const int level,
                                                        __global const LbvhLevel* levels,
                                                        __global const LbvhNode* nodes,
                                                        const BuildParams params,
                                                        __global int* partials) {
    level_count_item(level, levels, nodes, params, partials);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void level_offsets(const int level,
                                                          __global LbvhLevel* levels,
                                                          __global int* partials, const int items,
                                                          __global LbvhTotals* totals) {
    level_offsets_item(level, levels, partials, items, totals);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void level_write(
    const int level, __global const LbvhLevel* levels, __global const ulong* pairs,
    __global const int* partials, const BuildParams params, __global LbvhNode* nodes) {
    level_write_item(level, levels, pairs, partials, params, nodes);
}

/* Per level bottom-up (summarize.h). */
__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void summarize_level(
    const int level, __global const LbvhLevel* levels, __global const LbvhNode* nodes,
    __global const int* ids, __global const Aabb* boxes, __global const Aabb* root_box,
    const BuildParams params, __global LbvhSummary* summaries, __global int* sizes) {
    summarize_level_item(level, levels, nodes, ids, boxes, root_box, params, summaries, sizes);
}

/* The tree (emit.h): placed per level top-down, then written at once. */
__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void place_level(
    const int level, __global const LbvhLevel* levels, __global const LbvhNode* nodes,
    __global const LbvhSummary* summaries, __global const int* sizes, __global int2* placements) {
    place_level_item(level, levels, nodes, summaries, sizes, placements);
}

__kernel REEL_GROUP_SIZE(REEL_WG_LBVH) void emit_nodes(__global const LbvhTotals* totals,
                                                       __global const LbvhNode* nodes,
                                                       __global const LbvhSummary* summaries,
                                                       __global const int2* placements,
                                                       __global BvhNode* out) {
    emit_nodes_item(totals, nodes, summaries, placements, out);
}
