/* The task queue, one level at a time (Sopin et al.: "all nodes of a level in the same
 * launches"). Three launches per level (one, emit_level, for a level of one plan group),
 * each over the level's tasks cut into plan groups of REEL_PLAN_TASKS tasks, so that on a GPU
 * the work spreads over many work-groups:
 *  - emit_count: each group counts its tasks' node slots and next-level tasks;
 *  - emit_write: turns the split decisions into child nodes, next-level tasks and subtree
 *    records (children under small_threshold, small_stage.h), and counts the stage
 *    work of the tasks it wrote;
 *  - plan_write: sorts those children into stages and lays out the per-group arrays (large
 *    stage tasks first in stage_tasks and their groups first in the group map, so that each
 *    stage is one contiguous launch).
 * A group finds where its output starts by summing the counts of the groups before it: every
 * group reads all of them, but there are only tasks / REEL_PLAN_TASKS, so no launch is spent
 * on scanning them. Nothing is atomic but the depth maximum, and node and task numbering
 * follows task order, as the binned-cpu builder numbers them. Each level reads its counts
 * from the LevelCounters its planning wrote and writes the next level's into the other one;
 * the host reads them to size the next level's launches, or with overlap_levels the
 * launches of the level after it, for bounds (level_share.h). */

#ifndef REEL_KERNEL_PLAN_H
#define REEL_KERNEL_PLAN_H

#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "../shared/bvh_node.h"
#include "child_centroids.h"
#include "group_loop.h"
#include "group_scan.h"
#include "node_write.h"

#define REEL_CEIL_DIV(a, b) (((a) + (b)-1) / (b))

/* EmitCounts and PlanCounts (kernels/shared/build_types.h), eight ints each, are summed and
 * scanned as int8 lanes: this union is the only place that sees the lanes. */
typedef union CountLanes {
    EmitCounts emit;
    PlanCounts plan;
    int8 lanes;
} CountLanes;

REEL_INLINE CountLanes count_lanes(const int8 v) {
    CountLanes u;
    u.lanes = v;
    return u;
}

REEL_INLINE int8 emit_lanes(const EmitCounts c) {
    CountLanes u;
    u.emit = c;
    return u.lanes;
}

REEL_INLINE int8 plan_lanes(const PlanCounts c) {
    CountLanes u;
    u.plan = c;
    return u.lanes;
}

REEL_INLINE EmitCounts emit_counts_of_lanes(const int8 v) { return count_lanes(v).emit; }

REEL_INLINE PlanCounts plan_counts_of_lanes(const int8 v) { return count_lanes(v).plan; }

REEL_INLINE EmitCounts emit_counts_none(void) { return emit_counts_of_lanes((int8)(0)); }

REEL_INLINE PlanCounts plan_counts_none(void) { return plan_counts_of_lanes((int8)(0)); }

REEL_INLINE EmitCounts emit_counts_add(const EmitCounts a, const EmitCounts b) {
    return emit_counts_of_lanes(emit_lanes(a) + emit_lanes(b));
}

REEL_INLINE PlanCounts plan_counts_add(const PlanCounts a, const PlanCounts b) {
    return plan_counts_of_lanes(plan_lanes(a) + plan_lanes(b));
}

/* Counts of the work-items (or groups) before this one and of all of them. */
typedef struct EmitScan {
    EmitCounts before, total;
} EmitScan;

typedef struct PlanScan {
    PlanCounts before, total;
} PlanScan;

REEL_INLINE EmitScan emit_scan_of_lanes(const Int8Scan s) {
    EmitScan r;
    r.before = emit_counts_of_lanes(s.before);
    r.total = emit_counts_of_lanes(s.total);
    return r;
}

REEL_INLINE PlanScan plan_scan_of_lanes(const Int8Scan s) {
    PlanScan r;
    r.before = plan_counts_of_lanes(s.before);
    r.total = plan_counts_of_lanes(s.total);
    return r;
}

REEL_INLINE EmitScan scan_emit_counts(__local int8* buf, const EmitCounts mine) {
    return emit_scan_of_lanes(group_scan_int8(buf, emit_lanes(mine)));
}

REEL_INLINE PlanScan scan_plan_counts(__local int8* buf, const PlanCounts mine) {
    return plan_scan_of_lanes(group_scan_int8(buf, plan_lanes(mine)));
}

/* From each work-item's part of the sums of the groups' partials before this group and of all
 * groups: the group's sums, known to every work-item. */
REEL_INLINE Int8Scan sum_over_groups(__local int8* buf, const int8 before, const int8 all) {
    Int8Scan s;
    s.before = group_scan_int8(buf, before).total;
    s.total = group_scan_int8(buf, all).total;
    return s;
}

/* The sum of the partials of the groups before this one and of all groups, by every
 * work-item of the group. */
REEL_INLINE EmitScan scan_emit_partials(__global const EmitCounts* partials, __local int8* buf) {
    const int g = (int)get_group_id(0), groups = (int)get_num_groups(0);
    int8 before = (int8)(0), all = (int8)(0);
    for (int j = (int)get_local_id(0); j < groups; j += REEL_WG_PLAN) {
        const int8 v = emit_lanes(partials[j]);
        all += v;
        if (j < g) before += v;
    }
    return emit_scan_of_lanes(sum_over_groups(buf, before, all));
}

REEL_INLINE PlanScan scan_plan_partials(__global const PlanCounts* partials, __local int8* buf) {
    const int g = (int)get_group_id(0), groups = (int)get_num_groups(0);
    int8 before = (int8)(0), all = (int8)(0);
    for (int j = (int)get_local_id(0); j < groups; j += REEL_WG_PLAN) {
        const int8 v = plan_lanes(partials[j]);
        all += v;
        if (j < g) before += v;
    }
    return plan_scan_of_lanes(sum_over_groups(buf, before, all));
}

/* This work-item's contiguous share of a group's items [first, first + count): numbering
 * follows item order only if each work-item's items are contiguous. */
REEL_INLINE int2 plan_share(const int first, const int count) {
    const int per = REEL_CEIL_DIV(count, REEL_WG_PLAN);
    const int lo = min(count, (int)get_local_id(0) * per);
    return (int2)(first + lo, first + min(count, lo + per));
}

/* The level's tasks of this group. */
REEL_INLINE int2 group_tasks(const int task_count) {
    const int first = (int)get_group_id(0) * REEL_PLAN_TASKS;
    return plan_share(first, clamp(task_count - first, 0, REEL_PLAN_TASKS));
}

/* Every task is large or medium: a smaller node is a subtree, recorded by the emission that
 * made it (emit_tasks). */
REEL_INLINE int stage_of(int count, BuildParams p) { return count > p.large_threshold ? 0 : 1; }

/* The stage work of a next-level task of n triangles. */
REEL_INLINE PlanCounts plan_counts(const int n, const BuildParams p) {
    PlanCounts c = plan_counts_none();
    c.triangles = n;
    if (stage_of(n, p) == 0) {
        const int groups = REEL_CEIL_DIV(n, REEL_TPG_LARGE);
        c.large_tasks = 1;
        c.large_groups = groups;
        c.reduce_groups = REEL_CEIL_DIV(groups, REEL_REDUCE_FANIN);
    } else {
        c.medium_tasks = 1;
        c.medium_groups = REEL_CEIL_DIV(n, REEL_TPG_MEDIUM);
    }
    return c;
}

/* The emit counts of one child (child_kind(), kernels/shared/build_params.h); its node slot is
 * counted with its sibling's. */
REEL_INLINE EmitCounts child_counts(const int count, const BuildParams p) {
    EmitCounts c = emit_counts_none();
    const int kind = child_kind(count, p);
    c.tasks = kind == REEL_CHILD_TASK;
    c.subtrees = kind == REEL_CHILD_SUBTREE;
    c.subtree_triangles = kind == REEL_CHILD_SUBTREE ? count : 0;
    return c;
}

/* Node slots, next-level tasks and subtrees of task i: a split task's children as a pair at
 * the next free slots, each a leaf, a subtree or a task (child_kind). A subtree's nodes below
 * its root get their slots after the last level (place_subtrees). */
REEL_INLINE EmitCounts emit_counts(const int i, __global const BuildTask* tasks,
                                   __global const SplitDecision* decisions,
                                   __global const int* cursors, const BuildParams p) {
    if (decisions[i].mode == REEL_SPLIT_LEAF) return emit_counts_none();
    const int nl = cursors[2 * i] - tasks[i].begin, nr = tasks[i].count - nl;
    EmitCounts c = emit_counts_add(child_counts(nl, p), child_counts(nr, p));
    c.node_slots = 2;
    return c;
}

REEL_INLINE EmitCounts sum_emit_counts(const int2 share, __global const BuildTask* tasks,
                                       __global const SplitDecision* decisions,
                                       __global const int* cursors, const BuildParams p) {
    EmitCounts mine = emit_counts_none();
    for (int i = share.x; i < share.y; ++i)
        mine = emit_counts_add(mine, emit_counts(i, tasks, decisions, cursors, p));
    return mine;
}

/* emit_count: each plan group's emit counts, which emit_write's groups sum to find where their
 * output starts. */
REEL_INLINE void emit_count_group(__global const LevelCounters* level,
                                  __global const BuildTask* tasks,
                                  __global const SplitDecision* decisions,
                                  __global const int* cursors, const BuildParams params,
                                  __global EmitCounts* emit_partials, __local int8* buf) {
    const EmitCounts mine =
        sum_emit_counts(group_tasks(level->tasks), tasks, decisions, cursors, params);
    const EmitScan s = scan_emit_counts(buf, mine);
    if (get_local_id(0) == 0) emit_partials[get_group_id(0)] = s.total;
}

/* Whether the level's output overflows the node array or the task queue; every group of
 * emit_write and plan_write decides it alike from the emit totals. */
REEL_INLINE int emit_overflows(const EmitCounts total, const int node_base, const int node_capacity,
                               const int task_capacity) {
    return node_base + total.node_slots > node_capacity || total.tasks > task_capacity;
}

REEL_INLINE SubtreeRecord subtree_record(const BuildTask t, const int parity) {
    SubtreeRecord r;
    r.task = t;
    r.parity = parity;
    r.pad0 = r.pad1 = r.pad2 = 0;
    return r;
}

/* Turns the split decisions of this work-item's tasks into nodes, next-level tasks and
 * subtree records, from node slot `slot`, task `child_task` and record `subtree` on; returns
 * the plan counts of the tasks it wrote. A child of at most leaf_size triangles is a leaf at
 * once (its box filled in by finalize_leaves), one under small_threshold a subtree for
 * build_subtrees, a larger one a task of the next level. */
REEL_INLINE PlanCounts emit_tasks(const int2 share, int slot, int child_task, int subtree,
                                  __global const BuildTask* tasks,
                                  __global const SplitDecision* decisions,
                                  __global const int* cursors, const BuildParams params,
                                  __global const ChildCentroids* child_centroids,
                                  __global SubtreeRecord* subtrees, const int parity_in,
                                  __global BvhNode* nodes, __global int* node_aux,
                                  __global BuildTask* next_tasks, __global BuildTotals* totals) {
    PlanCounts planned = plan_counts_none();
    int deepest = 0; /* of this work-item's leaves; one atomic_max per work-item below */
    for (int i = share.x; i < share.y; ++i) {
        const BuildTask t = tasks[i];
        const SplitDecision d = decisions[i];
        if (d.mode == REEL_SPLIT_LEAF) {
            write_node_links(&nodes[t.node], t.begin, t.count);
            node_aux[t.node] = parity_in;
            deepest = max(deepest, t.depth);
            continue;
        }
        const int pair = slot;
        slot += 2;
        write_node_links(&nodes[t.node], pair, 0);
        const int nl = cursors[2 * i] - t.begin;
        for (int side = 0; side < 2; ++side) {
            const int node = pair + side;
            const int begin = side == 0 ? t.begin : t.begin + nl;
            const int count = side == 0 ? nl : t.count - nl;
            const int kind = child_kind(count, params);
            if (kind == REEL_CHILD_LEAF) {
                write_node_links(&nodes[node], begin, count);
                node_aux[node] = (1 - parity_in) | REEL_AUX_NEEDS_BOX;
                deepest = max(deepest, t.depth + 1);
                continue;
            }
            BuildTask c;
            c.node = node;
            c.begin = begin;
            c.count = count;
            c.depth = t.depth + 1;
            /* an index split's children keep the node's centroid bounds */
            c.centroids = d.mode == REEL_SPLIT_SAH ? child_centroids_side(&child_centroids[i], side)
                                                   : t.centroids;
            if (kind == REEL_CHILD_SUBTREE) {
                subtrees[subtree++] = subtree_record(c, 1 - parity_in);
                continue;
            }
            next_tasks[child_task++] = c;
            planned = plan_counts_add(planned, plan_counts(count, params));
        }
    }
    if (deepest > 0) atomic_max(&totals->max_depth, deepest);
    return planned;
}

/* emit_write: each plan group writes its tasks' children from where the groups before it
 * end, and its plan counts, which plan_write's groups sum to find where their output starts. */
REEL_INLINE void emit_write_group(
    __global const LevelCounters* level, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const int* cursors, const BuildParams params,
    const int node_capacity, const int task_capacity, __global const EmitCounts* emit_partials,
    __global PlanCounts* plan_partials, __global const ChildCentroids* child_centroids,
    __global SubtreeRecord* subtrees, const int parity_in, __global BvhNode* nodes,
    __global int* node_aux, __global BuildTask* next_tasks, __global BuildTotals* totals,
    __local int8* buf) {
    const int node_base = level->nodes;
    const EmitScan emitted = scan_emit_partials(emit_partials, buf);
    const int2 share = group_tasks(level->tasks);
    const EmitScan group =
        scan_emit_counts(buf, sum_emit_counts(share, tasks, decisions, cursors, params));
    const int overflow = emit_overflows(emitted.total, node_base, node_capacity, task_capacity);
    const PlanCounts planned =
        overflow
            ? plan_counts_none()
            : emit_tasks(share, node_base + emitted.before.node_slots + group.before.node_slots,
                         emitted.before.tasks + group.before.tasks,
                         level->subtrees + emitted.before.subtrees + group.before.subtrees, tasks,
                         decisions, cursors, params, child_centroids, subtrees, parity_in, nodes,
                         node_aux, next_tasks, totals);
    const PlanScan p = scan_plan_counts(buf, planned);
    if (get_local_id(0) == 0) plan_partials[get_group_id(0)] = p.total;
}

/* The last k in [0, count) with first[k] <= j, where first[0] = 0 <= j and first is
 * nondecreasing: the task whose groups [first[k], first[k + 1]) hold group j (tasks with no
 * groups of the kind have first[k] == first[k + 1] and are skipped). */
REEL_INLINE int owner_of(__local const int* first, const int count, const int j) {
    int lo = 0, hi = count;
    while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (first[mid] <= j)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* Per child of a plan group: its first large and medium binning group, counted from the
 * group's own first, and its stage task index. */
typedef struct PlanScratch {
    int large_first[2 * REEL_PLAN_TASKS], medium_first[2 * REEL_PLAN_TASKS];
    int stage_index[2 * REEL_PLAN_TASKS];
} PlanScratch;

/* Plans a group's next-level tasks [first, first + count), this work-item's share of them
 * at `share`: `level` holds the plan counts of the groups before this one and of the whole
 * level, `group` those of the work-items before this one and of the whole group. The
 * group-map entries are written by all work-items of the group, each finding its entry's
 * task by a binary search, so that a task of thousands of groups is not mapped by one. */
REEL_INLINE void plan_children(const int first, const int count, const int2 share,
                               const PlanScan level, const PlanScan group, const int group_capacity,
                               __global const BuildTask* tasks, const BuildParams params,
                               __global StageTask* stage_tasks, __global GroupMap* groups,
                               __global GroupMap* reduce_map, __local PlanScratch* scratch) {
    const PlanCounts total = level.total, at = plan_counts_add(level.before, group.before);
    const int group_overflow = total.large_groups + total.medium_groups > group_capacity;
    /* Large stage tasks and their groups first, then the medium ones (level_share.h). */
    int stage_l = at.large_tasks, stage_m = total.large_tasks + at.medium_tasks;
    int group_l = at.large_groups, group_m = total.large_groups + at.medium_groups;
    int reduce = at.reduce_groups;
    const int group_l0 = level.before.large_groups;
    const int group_m0 = total.large_groups + level.before.medium_groups;
    for (int i = share.x; i < share.y && !group_overflow; ++i) {
        const BuildTask t = tasks[i];
        const int s = stage_of(t.count, params), k = i - first;
        scratch->large_first[k] = group_l - group_l0;
        scratch->medium_first[k] = group_m - group_m0;
        const int ng = REEL_CEIL_DIV(t.count, s == 0 ? REEL_TPG_LARGE : REEL_TPG_MEDIUM);
        const int si = s == 0 ? stage_l++ : stage_m++;
        scratch->stage_index[k] = si;
        StageTask st;
        st.task = i;
        st.first_group = s == 0 ? group_l : group_m;
        st.groups = ng;
        st.first_reduced = 0;
        st.reduced = 0;
        st.pad0 = st.pad1 = st.pad2 = 0;
        if (s == 0) {
            group_l += ng;
            st.first_reduced = reduce;
            st.reduced = REEL_CEIL_DIV(ng, REEL_REDUCE_FANIN);
            for (int r = 0; r < st.reduced; ++r) {
                GroupMap rm;
                rm.stage_task = si;
                rm.index_in_task = reduce + r; /* output slot */
                rm.begin = st.first_group + r * REEL_REDUCE_FANIN;
                rm.end = min(st.first_group + ng, rm.begin + REEL_REDUCE_FANIN);
                reduce_map[reduce + r] = rm;
            }
            reduce += st.reduced;
        } else {
            group_m += ng;
        }
        stage_tasks[si] = st;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    const int large_groups = group.total.large_groups, medium_groups = group.total.medium_groups;
    GROUP_LOOP_BEGIN(j, 0, group_overflow ? 0 : large_groups + medium_groups)
        const int large = j < large_groups, local_j = large ? j : j - large_groups;
        __local const int* firsts = large ? scratch->large_first : scratch->medium_first;
        const int k = owner_of(firsts, count, local_j);
        const BuildTask t = tasks[first + k];
        const int tpg = large ? REEL_TPG_LARGE : REEL_TPG_MEDIUM;
        GroupMap gm;
        gm.stage_task = scratch->stage_index[k];
        gm.index_in_task = local_j - firsts[k];
        gm.begin = t.begin + gm.index_in_task * tpg;
        gm.end = min(t.begin + t.count, gm.begin + tpg);
        groups[(large ? group_l0 : group_m0) + local_j] = gm;
    GROUP_LOOP_END
}

REEL_INLINE PlanCounts sum_plan_counts(const int2 share, __global const BuildTask* tasks,
                                       const BuildParams params) {
    PlanCounts mine = plan_counts_none();
    for (int i = share.x; i < share.y; ++i)
        mine = plan_counts_add(mine, plan_counts(tasks[i].count, params));
    return mine;
}

/* By one work-item of the planning launch: the next level's counts, which its kernels read
 * (level_share.h) and the host reads to bound the launches after it; `emitted` holds the
 * level's emit totals, `total` its children's plan totals. An overflow leaves the next level
 * empty, so that the launches already sized for it do nothing. */
REEL_INLINE void write_level_counters(__global const LevelCounters* level,
                                      __global LevelCounters* next, const EmitCounts emitted,
                                      const PlanCounts total, const int emit_overflow,
                                      const int task_overflow, const int group_capacity) {
    LevelCounters c;
    c.status = emit_overflow
                   ? (task_overflow ? REEL_STATUS_TASK_OVERFLOW : REEL_STATUS_NODE_OVERFLOW)
                   : (total.large_groups + total.medium_groups > group_capacity
                          ? REEL_STATUS_GROUP_OVERFLOW
                          : REEL_STATUS_OK);
    const int ok = c.status == REEL_STATUS_OK;
    c.tasks = ok ? emitted.tasks : 0;
    c.large_tasks = ok ? total.large_tasks : 0;
    c.medium_tasks = ok ? total.medium_tasks : 0;
    c.small_tasks = ok ? emitted.subtrees : 0;
    c.large_groups = ok ? total.large_groups : 0;
    c.medium_groups = ok ? total.medium_groups : 0;
    c.reduce_groups = ok ? total.reduce_groups : 0;
    c.triangles = ok ? total.triangles + emitted.subtree_triangles : 0;
    c.small_triangles = ok ? emitted.subtree_triangles : 0;
    c.nodes = level->nodes + emitted.node_slots;
    c.subtrees = level->subtrees + (emit_overflow ? 0 : emitted.subtrees);
    c.first_bad = level->first_bad;
    c.pad0 = c.pad1 = c.pad2 = 0;
    *next = c;
}

/* plan_write: group g plans the children that emit_write's group g wrote, so the per-group
 * arrays of the next level come out in task order. */
REEL_INLINE void plan_write_group(__global const LevelCounters* level, const int node_capacity,
                                  const int task_capacity, __global const BuildTask* tasks,
                                  __global const EmitCounts* emit_partials,
                                  __global const PlanCounts* plan_partials,
                                  const BuildParams params, __global StageTask* stage_tasks,
                                  __global GroupMap* groups, __global GroupMap* reduce_map,
                                  const int group_capacity, __global LevelCounters* next,
                                  __local int8* buf, __local PlanScratch* scratch) {
    const int g = (int)get_group_id(0);
    const int node_base = level->nodes;
    const EmitScan emitted = scan_emit_partials(emit_partials, buf);
    const int overflow = emit_overflows(emitted.total, node_base, node_capacity, task_capacity);
    const int first = emitted.before.tasks, count = overflow ? 0 : emit_partials[g].tasks;
    const PlanScan planned = scan_plan_partials(plan_partials, buf);
    const int2 share = plan_share(first, count);
    const PlanScan group = scan_plan_counts(buf, sum_plan_counts(share, tasks, params));
    plan_children(first, count, share, planned, group, group_capacity, tasks, params, stage_tasks,
                  groups, reduce_map, scratch);
    if (g == 0 && get_local_id(0) == 0)
        write_level_counters(level, next, emitted.total, planned.total, overflow,
                             emitted.total.tasks > task_capacity, group_capacity);
}

/* emit_level: a level of at most REEL_PLAN_TASKS tasks, emit_count, emit_write and plan_write
 * in one launch of one group, whose scans are the level's. */
REEL_INLINE void emit_level_group(
    __global const LevelCounters* level, __global const BuildTask* tasks,
    __global const SplitDecision* decisions, __global const int* cursors, const BuildParams params,
    const int node_capacity, const int task_capacity,
    __global const ChildCentroids* child_centroids, __global SubtreeRecord* subtrees,
    const int parity_in, __global BvhNode* nodes, __global int* node_aux,
    __global BuildTask* next_tasks, __global StageTask* stage_tasks, __global GroupMap* groups,
    __global GroupMap* reduce_map, const int group_capacity, __global BuildTotals* totals,
    __global LevelCounters* next, __local int8* buf, __local PlanScratch* scratch) {
    const int node_base = level->nodes;
    const int2 share = group_tasks(level->tasks);
    const EmitScan emitted =
        scan_emit_counts(buf, sum_emit_counts(share, tasks, decisions, cursors, params));
    const int overflow = emit_overflows(emitted.total, node_base, node_capacity, task_capacity);
    if (!overflow)
        emit_tasks(share, node_base + emitted.before.node_slots, emitted.before.tasks,
                   level->subtrees + emitted.before.subtrees, tasks, decisions, cursors, params,
                   child_centroids, subtrees, parity_in, nodes, node_aux, next_tasks, totals);
    barrier(CLK_GLOBAL_MEM_FENCE); /* the next-level tasks are planned by other work-items */
    const int count = overflow ? 0 : emitted.total.tasks;
    const int2 plan = plan_share(0, count);
    const PlanScan group = scan_plan_counts(buf, sum_plan_counts(plan, next_tasks, params));
    PlanScan planned;
    planned.before = plan_counts_none();
    planned.total = group.total;
    plan_children(0, count, plan, planned, group, group_capacity, next_tasks, params, stage_tasks,
                  groups, reduce_map, scratch);
    if (get_local_id(0) == 0)
        write_level_counters(level, next, emitted.total, group.total, overflow,
                             emitted.total.tasks > task_capacity, group_capacity);
}

/* plan_root, level 0: the root over all triangles, planned by plan_write as the one child of
 * a level before the first (of one task, whose split used node 0), emitted by its one group:
 * a task, or under small_threshold triangles the one subtree of the build and no level at
 * all. By work-item 0. */
REEL_INLINE void plan_root_item(__global BuildTask* tasks, __global const Aabb* root_centroids,
                                __global const int* first_bad, const int n,
                                const BuildParams params, __global EmitCounts* emit_partials,
                                __global PlanCounts* plan_partials,
                                __global SubtreeRecord* subtrees,
                                __global LevelCounters* before_root) {
    BuildTask root;
    root.node = 0;
    root.begin = 0;
    root.count = n;
    root.depth = 0;
    root.centroids = root_centroids[0];
    EmitCounts emitted = emit_counts_none();
    if (n < params.small_threshold) {
        subtrees[0] = subtree_record(root, 0);
        emitted.subtrees = 1;
        emitted.subtree_triangles = n;
        plan_partials[0] = plan_counts_none();
    } else {
        tasks[0] = root;
        emitted.tasks = 1;
        plan_partials[0] = plan_counts(n, params);
    }
    emit_partials[0] = emitted;
    LevelCounters c;
    c.tasks = 1;
    c.large_tasks = c.medium_tasks = c.small_tasks = 0;
    c.large_groups = c.medium_groups = c.reduce_groups = 0;
    c.nodes = 1;
    c.first_bad = first_bad[0];
    c.status = REEL_STATUS_OK;
    c.triangles = n;
    c.small_triangles = 0;
    c.subtrees = 0;
    c.pad0 = c.pad1 = c.pad2 = 0;
    *before_root = c;
}

#endif
