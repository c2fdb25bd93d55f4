/* The device SAH BVH builder of Sopin, Bogolepov and Ulyanov (GraphiCon 2011), as one
 * program. Compile-time switches (set by bvh/gpu_builder.cpp from BuildSettings and the
 * device's launch shape): REEL_BINS_MAX, REEL_WG_LM, REEL_WG_SMALL, REEL_WG_PLAN, REEL_TPG_LARGE,
 * REEL_TPG_MEDIUM, REEL_REDUCE_FANIN, REEL_STRIDED_LOOPS. */
#define REEL_BINS_SPACE __local

#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/sah.h"
#include "binning.h"
#include "child_centroids.h"
#include "group_scan.h"
#include "level_share.h"
#include "node_write.h"

#define REEL_WG REEL_WG_PLAN
/* In this order: bin.cl finishes sole-group nodes with split.cl's and partition.cl's
 * helpers, and subtree.cl places subtrees with plan.cl's shares. */
// clang-format off
#include "prim_bounds.cl"
#include "reduce_bins.cl"
#include "split.cl"
#include "partition.cl"
#include "bin.cl"
#include "plan.cl"
#include "subtree.cl"
#include "finalize.cl"
// clang-format on
