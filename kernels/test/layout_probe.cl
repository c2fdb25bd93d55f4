/* Writes sizeof/offsetof of every shared struct as the device compiler sees them, so a test
 * can compare them with the host's (tests/kernels/host/context_test.cpp). */
#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "../shared/primitive.h"
#include "../shared/wide_node.h"

#define PROBE(expr) out[n++] = (int)(expr)
#define offsetof(type, member) __builtin_offsetof(type, member)

__kernel void layout_probe(__global int* out) {
    int n = 0;
    PROBE(sizeof(BvhNode));
    PROBE(offsetof(BvhNode, left_or_first));
    PROBE(offsetof(BvhNode, max_x));
    PROBE(offsetof(BvhNode, count));
    PROBE(sizeof(Triangle));
    PROBE(offsetof(Triangle, v1));
    PROBE(offsetof(Triangle, v2));
    PROBE(sizeof(Aabb));
    PROBE(offsetof(Aabb, hi));
    PROBE(sizeof(BuildParams));
    PROBE(offsetof(BuildParams, k_traversal));
    PROBE(offsetof(BuildParams, small_threshold));
    PROBE(offsetof(BuildParams, top_bins_threshold));
    PROBE(sizeof(WideNode));
    PROBE(offsetof(WideNode, child));
    PROBE(offsetof(WideNode, count));
    PROBE(sizeof(Bounds6));
    PROBE(offsetof(Bounds6, hi));
    out[n] = -1;
}
