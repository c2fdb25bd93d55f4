/* The task queue, one level at a time (Sopin et al.: "all nodes of a level in the same
 * launches"). plan_tasks() sorts the level's tasks into stages and lays out the per-group
 * arrays; emit_level turns the level's split decisions into child nodes and the next
 * level's tasks, then plans that level. Both run as one work-group, chunked scans over the
 * task list, so node and task numbering follows task order: deterministic, no atomics.
 * The host reads LevelCounters once per level to size the next launches. */

#define REEL_CEIL_DIV(a, b) (((a) + (b)-1) / (b))

/* Exclusive scan of one int per work-item, in place; returns the total, which it keeps in
 * values[REEL_WG_PLAN]. Serial over the group (it is small) in work-item 0. */
REEL_INLINE int scan_group(__local int* values) {
    barrier(CLK_LOCAL_MEM_FENCE);
    if (get_local_id(0) == 0) {
        int sum = 0;
        for (int w = 0; w < REEL_WG_PLAN; ++w) {
            const int v = values[w];
            values[w] = sum;
            sum += v;
        }
        values[REEL_WG_PLAN] = sum;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    const int total = values[REEL_WG_PLAN];
    barrier(CLK_LOCAL_MEM_FENCE); /* before the caller reuses values */
    return total;
}

REEL_INLINE int stage_of(int count, BuildParams p) {
    return count > p.large_threshold ? 0 : (count >= p.small_threshold ? 1 : 2);
}

/* Lays out the stages of `task_count` tasks; large stage tasks come first in stage_tasks and
 * their groups first in the group map, so each stage is one contiguous launch. */
REEL_INLINE void plan_tasks(__global const BuildTask* tasks, const int task_count,
                            const BuildParams p, __global StageTask* stage_tasks,
                            __global GroupMap* groups, __global GroupMap* reduce_map,
                            __global int* small_tasks, __global LevelCounters* counters,
                            const int task_capacity, const int group_capacity, __local int* scan) {
    const int lid = (int)get_local_id(0);
    const int per = REEL_CEIL_DIV(task_count, REEL_WG_PLAN);
    const int lo = min(task_count, lid * per), hi = min(task_count, lo + per);
    /* large, medium, small tasks; large, medium, reduce groups; triangles of all tasks, of
     * the small ones */
    int c[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (int i = lo; i < hi; ++i) {
        const int n = tasks[i].count, s = stage_of(n, p);
        c[s] += 1;
        c[6] += n;
        if (s == 2) c[7] += n;
        if (s == 0) {
            const int gl = REEL_CEIL_DIV(n, REEL_TPG_LARGE);
            c[3] += gl;
            c[5] += REEL_CEIL_DIV(gl, REEL_REDUCE_FANIN);
        } else if (s == 1) {
            c[4] += REEL_CEIL_DIV(n, REEL_TPG_MEDIUM);
        }
    }
    int base[8], total[8];
    for (int k = 0; k < 8; ++k) {
        scan[lid] = c[k];
        total[k] = scan_group(scan);
        base[k] = scan[lid];
    }
    const int overflow = total[3] + total[4] > group_capacity;
    int stage_l = base[0], stage_m = total[0] + base[1], small = base[2];
    int group_l = base[3], group_m = total[3] + base[4], reduce = base[5];
    for (int i = lo; i < hi && !overflow; ++i) {
        const BuildTask t = tasks[i];
        const int s = stage_of(t.count, p);
        if (s == 2) {
            small_tasks[small++] = i;
            continue;
        }
        const int tpg = s == 0 ? REEL_TPG_LARGE : REEL_TPG_MEDIUM;
        const int ng = REEL_CEIL_DIV(t.count, tpg);
        const int si = s == 0 ? stage_l++ : stage_m++;
        int* group_cursor = s == 0 ? &group_l : &group_m;
        StageTask st;
        st.task = i;
        st.first_group = *group_cursor;
        st.groups = ng;
        st.first_reduced = 0;
        st.reduced = 0;
        st.pad0 = st.pad1 = st.pad2 = 0;
        for (int k = 0; k < ng; ++k) {
            GroupMap gm;
            gm.stage_task = si;
            gm.index_in_task = k;
            gm.begin = t.begin + k * tpg;
            gm.end = min(t.begin + t.count, gm.begin + tpg);
            groups[*group_cursor + k] = gm;
        }
        *group_cursor += ng;
        if (s == 0) {
            st.first_reduced = reduce;
            st.reduced = REEL_CEIL_DIV(ng, REEL_REDUCE_FANIN);
            for (int k = 0; k < st.reduced; ++k) {
                GroupMap rm;
                rm.stage_task = si;
                rm.index_in_task = reduce + k; /* output slot */
                rm.begin = st.first_group + k * REEL_REDUCE_FANIN;
                rm.end = min(st.first_group + ng, rm.begin + REEL_REDUCE_FANIN);
                reduce_map[reduce + k] = rm;
            }
            reduce += st.reduced;
        }
        stage_tasks[si] = st;
    }
    if (lid == 0) {
        counters->tasks = task_count;
        counters->large_tasks = total[0];
        counters->medium_tasks = total[1];
        counters->small_tasks = total[2];
        counters->large_groups = total[3];
        counters->medium_groups = total[4];
        counters->reduce_groups = total[5];
        counters->triangles = total[6];
        counters->small_triangles = total[7];
        if (overflow) counters->status = REEL_STATUS_GROUP_OVERFLOW;
        if (task_count > task_capacity) counters->status = REEL_STATUS_TASK_OVERFLOW;
    }
}

#define REEL_PLAN_ARGS                                                                    \
    const BuildParams params, __global StageTask *stage_tasks, __global GroupMap *groups, \
        __global GroupMap *reduce_map, __global int *small_tasks,                         \
        __global LevelCounters *counters, const int task_capacity, const int group_capacity

/* Level 0: the root task over all triangles. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_PLAN, 1, 1))) void plan_root(
    __global BuildTask* tasks, __global const Aabb* root_centroids, __global const int* first_bad,
    const int n, REEL_PLAN_ARGS) {
    __local int scan[REEL_WG_PLAN + 1];
    if (get_local_id(0) == 0) {
        BuildTask root;
        root.node = 0;
        root.begin = 0;
        root.count = n;
        root.depth = 0;
        root.centroids = root_centroids[0];
        tasks[0] = root;
        counters->nodes = 1;
        counters->first_bad = first_bad[0];
    }
    barrier(CLK_GLOBAL_MEM_FENCE);
    plan_tasks(tasks, 1, params, stage_tasks, groups, reduce_map, small_tasks, counters,
               task_capacity, group_capacity, scan);
}

/* Node slots of every task of the level, in task order: a split task's children as a pair
 * at the next free slots; a small task's subtree (built by build_subtrees) its node count
 * minus its root, which place_subtrees fills. A child of at most leaf_size triangles is a
 * leaf at once (its box filled in by finalize_leaves); a larger one becomes a task of the
 * next level. So nodes are numbered as the binned-cpu builder numbers them: level by level,
 * tasks in order. */
__kernel __attribute__((reqd_work_group_size(REEL_WG_PLAN, 1, 1))) void emit_level(
    __global const BuildTask* tasks, __global const SplitDecision* decisions,
    __global const int* cursors, __global const ChildCentroids* child_centroids,
    __global const int* subtree_nodes, __global int* subtree_base, const int parity_in,
    __global BvhNode* nodes, __global int* node_aux, const int node_capacity,
    __global BuildTask* next_tasks, REEL_PLAN_ARGS) {
    __local int scan[REEL_WG_PLAN + 1];
    const int lid = (int)get_local_id(0);
    const int task_count = counters->tasks, node_base = counters->nodes;
    const int per = REEL_CEIL_DIV(task_count, REEL_WG_PLAN);
    const int lo = min(task_count, lid * per), hi = min(task_count, lo + per);
    int slots = 0, children = 0;
    for (int i = lo; i < hi; ++i) {
        const int mode = decisions[i].mode;
        if (mode == REEL_SPLIT_LEAF) continue;
        if (mode == REEL_SPLIT_SUBTREE) {
            slots += subtree_nodes[i] - 1;
            continue;
        }
        const int nl = cursors[2 * i] - tasks[i].begin, nr = tasks[i].count - nl;
        slots += 2;
        children += (nl > params.leaf_size) + (nr > params.leaf_size);
    }
    scan[lid] = slots;
    const int total_slots = scan_group(scan);
    int slot = node_base + scan[lid];
    scan[lid] = children;
    const int total_children = scan_group(scan);
    int child_task = scan[lid];
    const int overflow = node_base + total_slots > node_capacity || total_children > task_capacity;
    int deepest = 0; /* of this work-item's leaves; one atomic_max per work-item below */
    for (int i = lo; i < hi && !overflow; ++i) {
        const BuildTask t = tasks[i];
        const SplitDecision d = decisions[i];
        if (d.mode == REEL_SPLIT_LEAF) {
            write_node_links(&nodes[t.node], t.begin, t.count);
            node_aux[t.node] = parity_in;
            deepest = max(deepest, t.depth);
            continue;
        }
        if (d.mode == REEL_SPLIT_SUBTREE) {
            subtree_base[i] = slot;
            slot += subtree_nodes[i] - 1;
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
            if (count <= params.leaf_size) {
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
            next_tasks[child_task++] = c;
        }
    }
    if (deepest > 0) atomic_max(&counters->max_depth, deepest);
    barrier(CLK_GLOBAL_MEM_FENCE);
    if (lid == 0) {
        counters->nodes = node_base + total_slots;
        if (overflow)
            counters->status = total_children > task_capacity ? REEL_STATUS_TASK_OVERFLOW
                                                              : REEL_STATUS_NODE_OVERFLOW;
    }
    plan_tasks(next_tasks, overflow ? 0 : total_children, params, stage_tasks, groups, reduce_map,
               small_tasks, counters, task_capacity, group_capacity, scan);
}
