#ifndef REEL_TRACE_TRAVERSE_H
#define REEL_TRACE_TRAVERSE_H
/* BVH traversal for the trace kernels: closest_hit() (near child first, a private stack whose
 * entries remember their entry distance so that subtrees behind a closer hit are skipped) and
 * any_hit() (shadow rays: the first blocker wins) over a SceneGeometry, whose nodes are the
 * 8-wide trace-time tree that renderer/trace/wide_layout derives on the device after every build
 * (traverse_wide.h). Traversing the builder's binary tree as built was slower per primary ray,
 * the layout's time included (kernels/NOTES.md), and was removed. The hits depend on the tree only among triangles hit at exactly the same t:
 * the closest t is the same for every builder's tree (tests/renderer/wide_layout_test.cpp). */

/* Far slab distances are (bound - org) * (inv_dir * REEL_SLAB_FAR_SCALE), so that a ray that
 * truly touches a box is never culled (Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013). The
 * near distance (bound - org) * inv_dir carries three roundings (inv_dir, the difference, the
 * product), at most a factor (1 + u)^3 too far, u = 2^-24; the far one carries four (the scaled
 * inverse is rounded too), at most (1 - u)^4 too near. The scale must cover both:
 * (1 + u)^3 / (1 - u)^4 < 1 + 7.001 u, and the first float above that is 1 + 8u (4 ulp(1)).
 * Ize's 1 + 2 gamma(3), gamma(n) = n u / (1 - n u), is for scaling the far distance after the
 * product; scaling the inverse once per ray takes a multiply off every slab test's chain. */
#define REEL_SLAB_FAR_SCALE 1.00000048f

#include "../shared/bvh_node.h"
#include "../shared/primitive.h"
#include "../shared/trace_types.h"
#include "../shared/wide_node.h"
#include "intersect.h"

/* What a traversal reports besides its hit. overflow: a stack overflowed (impossible for trees
 * within the depth cap; reported, never silent). The work counts are kept only by the
 * counting variant of the trace programs (-D REEL_COUNT_WORK, Tracer::set_work_counting):
 * wide nodes fetched and slab-tested, and ray/triangle tests. Counts, unlike times, are the
 * same on every run and every machine, which is what `reel bench error` ranks trees by. */
typedef struct TraversalCounters {
    int overflow;
    uint node_visits;
    uint triangle_tests;
} TraversalCounters;

REEL_INLINE TraversalCounters traversal_counters(void) {
    TraversalCounters c;
    c.overflow = 0;
    c.node_visits = c.triangle_tests = 0;
    return c;
}

#ifdef REEL_COUNT_WORK
#define REEL_COUNT(counters, field, n) ((counters)->field += (uint)(n))
#else
#define REEL_COUNT(counters, field, n) ((void)0)
#endif

typedef struct SceneGeometry {
    __global const Triangle* triangles;   /* scene order: hit.prim indexes it */
    __global const WideNode* nodes;       /* what traversal walks */
    __global const BvhNode* binary_nodes; /* the builder's tree, for its big leaves */
    __global const int* tri_indices;      /* the builder's leaf ranges index this */
    i32 triangle_count;
} SceneGeometry;

REEL_INLINE SceneGeometry scene_geometry(__global const Triangle* triangles,
                                         __global const WideNode* nodes,
                                         __global const BvhNode* binary_nodes,
                                         __global const int* tri_indices, i32 triangle_count) {
    SceneGeometry g;
    g.triangles = triangles;
    g.nodes = nodes;
    g.binary_nodes = binary_nodes;
    g.tri_indices = tri_indices;
    g.triangle_count = triangle_count;
    return g;
}

#include "traverse_wide.h"

#endif
