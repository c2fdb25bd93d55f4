#ifndef REEL_SHARED_BUILD_TYPES_H
#define REEL_SHARED_BUILD_TYPES_H
/* The device builder's work records (bvh/gpu_builder.cpp, kernels/build/). The binned-cpu
 * builder reuses BuildTask and SplitDecision so both follow one decision procedure. */

#include "primitive.h"

/* One group's partial bounds of step 0 (kernels/build/bounds.h): the box and the centroid
 * box of its triangles, as 6 lows then 6 highs, so that the reductions run one loop over k.
 * The host only sizes the partials' buffer with it. */
typedef struct Bounds6 {
    float lo[6]; /* box lo xyz, centroid lo xyz */
    float hi[6]; /* box hi xyz, centroid hi xyz */
} Bounds6;

/* A node still to be split: its triangles are indices[begin, begin + count) of the level's
 * index buffer; `centroids` bounds their centroids (the binning range). */
typedef struct BuildTask {
    i32 node;
    i32 begin;
    i32 count;
    i32 depth;
    Aabb centroids;
} BuildTask;

#define REEL_SPLIT_LEAF 0  /* the task becomes a leaf */
#define REEL_SPLIT_SAH 1   /* bin index along `axis` < `position` goes left */
#define REEL_SPLIT_INDEX 2 /* triangle id <= `position` goes left (all centroids equal) */

/* node_aux, per node, what finalize_leaves does with a leaf: */
#define REEL_AUX_PARITY 1    /* its ids are in the second ping-pong index buffer, not the first */
#define REEL_AUX_NEEDS_BOX 2 /* made at emission without bins: its box is still to compute */
#define REEL_AUX_FINAL 4     /* a subtree's leaf: ids already in the output, box set */

/* The children's centroid bounds are not part of it: an SAH split's come from the
 * partition (ChildCentroids), an index split's children keep their parent's. Nor are the
 * children's counts: the partition's cursors give them. */
typedef struct SplitDecision {
    i32 mode;
    i32 axis;
    i32 position;
    i32 pad0;
} SplitDecision;

/* The centroid bounds of an SAH split's two children, gathered by the partition as it moves
 * each triangle (kernels/build/partition.h). Kept as order keys (float_order_key() of
 * kernels/build/binning.h: ints that sort as the floats do), lows then highs, so that the
 * work-groups of one node merge theirs with integer atomic_min/atomic_max: exact, so the same
 * bits in any order. */
typedef struct ChildCentroids {
    i32 lo[2][4]; /* [side][axis], w unused */
    i32 hi[2][4];
} ChildCentroids;

/* A large or medium task of the current level and where its work-groups sit. */
typedef struct StageTask {
    i32 task;        /* index into the level's task array */
    i32 first_group; /* its groups in the group map: [first_group, first_group + groups) */
    i32 groups;
    i32 first_reduced; /* large tasks: partials after the cross-group reduction */
    i32 reduced;       /* 0 for medium tasks: the split kernel reads the group partials */
    i32 pad0, pad1, pad2;
} StageTask;

/* Per work-group: which stage task it serves and which slice of that task's range. The
 * paper's "per-work-group arrays of node id and index in the node". */
typedef struct GroupMap {
    i32 stage_task;
    i32 index_in_task;
    i32 begin;
    i32 end;
} GroupMap;

/* A node of fewer than small_threshold triangles, recorded by the emission that made it and
 * finished as a whole subtree after the last level (kernels/build/small_stage.h): no task queue,
 * level or launch per level below it. Its triangles are at [begin, begin + count) of the
 * ping-pong buffers `parity`, which no later level touches. */
typedef struct SubtreeRecord {
    BuildTask task;
    i32 parity;
    i32 pad0, pad1, pad2;
} SubtreeRecord;

/* What a plan group's tasks emit (kernels/build/plan.h): child nodes, next-level tasks and
 * subtree records, so each group knows where its output starts from the groups before it. */
typedef struct EmitCounts {
    i32 node_slots;             /* two per split task */
    i32 tasks;                  /* children that are tasks of the next level */
    i32 subtrees;               /* children under small_threshold, recorded as subtrees */
    i32 subtree_triangles;      /* the triangles of those */
    i32 pad0, pad1, pad2, pad3; /* eight ints, as PlanCounts: both are scanned as int8 */
} EmitCounts;

/* The stage work of a plan group's next-level tasks: where their stage tasks and binning,
 * reduction and group-map entries start, summed over the groups before it. */
typedef struct PlanCounts {
    i32 large_tasks, medium_tasks;
    i32 large_groups, medium_groups; /* binning work-groups */
    i32 reduce_groups;               /* the large stage's cross-group reduction */
    i32 triangles;                   /* of the tasks */
    i32 pad0, pad1;
} PlanCounts;

/* What the host reads once, after the build: the deepest leaf's depth (root 0; an atomic_max)
 * and the node count, the levels' nodes and then every subtree's but its root. */
typedef struct BuildTotals {
    i32 max_depth;
    i32 nodes;
} BuildTotals;

/* Written by the planning kernel for the next level, whose kernels read their counts here and
 * the host once per level. */
typedef struct LevelCounters {
    i32 tasks; /* tasks in this level: its large and medium nodes, which split */
    i32 large_tasks, medium_tasks;
    i32 small_tasks; /* its small nodes, recorded as subtrees by the level above */
    i32 large_groups, medium_groups;
    i32 reduce_groups;   /* cross-group reduction work-groups for large tasks */
    i32 nodes;           /* nodes allocated so far, subtrees' but their roots not counted */
    i32 first_bad;       /* lowest index of a non-finite triangle, or n */
    i32 status;          /* REEL_STATUS_* */
    i32 triangles;       /* of all its nodes, small ones too (reel bench's bytes model) */
    i32 small_triangles; /* the part of them in small nodes */
    i32 subtrees;        /* SubtreeRecords written so far, this level's small nodes included */
    i32 pad0, pad1, pad2;
} LevelCounters;

#define REEL_STATUS_OK 0
#define REEL_STATUS_TASK_OVERFLOW 1
#define REEL_STATUS_GROUP_OVERFLOW 2
#define REEL_STATUS_NODE_OVERFLOW 3

REEL_STATIC_ASSERT(sizeof(Bounds6) == 48, bounds6_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(BuildTask) == 48, build_task_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(SplitDecision) == 16, split_decision_is_16_bytes);
REEL_STATIC_ASSERT(sizeof(ChildCentroids) == 64, child_centroids_is_64_bytes);
REEL_STATIC_ASSERT(sizeof(StageTask) == 32, stage_task_is_32_bytes);
REEL_STATIC_ASSERT(sizeof(GroupMap) == 16, group_map_is_16_bytes);
REEL_STATIC_ASSERT(sizeof(SubtreeRecord) == 64, subtree_record_is_64_bytes);
REEL_STATIC_ASSERT(sizeof(BuildTotals) == 8, build_totals_is_8_bytes);
REEL_STATIC_ASSERT(sizeof(EmitCounts) == 32, emit_counts_is_32_bytes);
REEL_STATIC_ASSERT(sizeof(PlanCounts) == 32, plan_counts_is_32_bytes);
REEL_STATIC_ASSERT(sizeof(LevelCounters) == 64, level_counters_is_64_bytes);

#endif
