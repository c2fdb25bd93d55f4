#ifndef REEL_SHARED_BUILD_PARAMS_H
#define REEL_SHARED_BUILD_PARAMS_H
/* The device view of reel::BuildSettings (bvh/build_settings.h). */

#include "cl_compat.h"

#define REEL_MAX_BINS 64
#define REEL_MAX_DEPTH_LIMIT 64

typedef struct BuildParams {
    i32 bins;
    i32 leaf_size;
    i32 max_leaf_size;
    i32 max_depth;
    float k_traversal;
    float k_intersect;
    i32 large_threshold;
    i32 small_threshold;
    i32 top_bins;           /* bins per axis for nodes above top_bins_threshold triangles */
    i32 top_bins_threshold;
    i32 pad0, pad1;
} BuildParams;

REEL_STATIC_ASSERT(sizeof(BuildParams) == 48, build_params_is_48_bytes);

/* How many bins a node of `count` triangles is binned into. The nodes near the root decide
 * most of the SAH cost and are few, so finer bins there cost little: measured on
 * TransmissionRoughnessTest, 16 bins everywhere give SAH 16.78, 64 bins above 4096
 * triangles 15.87 (Embree 15.86, full sweep 13.90). */
REEL_INLINE i32 bins_for_count(i32 count, BuildParams p) {
    return count > p.top_bins_threshold ? p.top_bins : p.bins;
}

#endif
