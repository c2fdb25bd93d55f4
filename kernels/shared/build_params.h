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
} BuildParams;

REEL_STATIC_ASSERT(sizeof(BuildParams) == 32, build_params_is_32_bytes);

#endif
