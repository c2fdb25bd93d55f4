/* reduce_large: the extra cross-group reduction of the large stage (Sopin et al.). A large
 * node has up to N / tris-per-group partials; each work-group here folds a run of at most
 * REEL_REDUCE_FANIN of them (map entry: [begin, end) of group partials into slot
 * index_in_task), so the split kernel merges few partials per node. Work-items own bins. */

__kernel __attribute__((reqd_work_group_size(REEL_WG_LM, 1, 1))) void reduce_large(
    __global const LevelCounters* level, __global const GroupMap* reduce_map,
    __global const Bin* partials, __global const BinHeader* partial_ids, __global Bin* reduced,
    __global BinHeader* reduced_ids, __global const StageTask* stage_tasks,
    __global const BuildTask* tasks, const BuildParams params) {
    const int item = spread_group(level->reduce_groups); /* level_share.h */
    if (item < 0) return;
    const GroupMap rm = reduce_map[item];
    const int nb = bins_for_count(tasks[stage_tasks[rm.stage_task].task].count, params);
    for (int j = (int)get_local_id(0); j < 3 * nb; j += REEL_WG_LM) {
        Bin acc = partials[rm.begin * REEL_BINS3 + j];
        for (int p = rm.begin + 1; p < rm.end; ++p)
            acc = bin_merge(acc, partials[p * REEL_BINS3 + j]);
        reduced[rm.index_in_task * REEL_BINS3 + j] = acc;
    }
    if (get_local_id(0) == 0) {
        BinHeader acc = partial_ids[rm.begin];
        for (int p = rm.begin + 1; p < rm.end; ++p) acc = bin_header_merge(acc, partial_ids[p]);
        reduced_ids[rm.index_in_task] = acc;
    }
}
