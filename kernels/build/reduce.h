/* reduce_large: the extra cross-group reduction of the large stage (Sopin et al.). A large
 * node has up to N / tris-per-group partials; each work-group here folds a run of at most
 * REEL_REDUCE_FANIN of them (map entry: [begin, end) of group partials into slot
 * index_in_task), so the split kernel merges few partials per node. Work-items own bins. */
#ifndef REEL_KERNEL_REDUCE_H
#define REEL_KERNEL_REDUCE_H

#include "../shared/bin.h"
#include "../shared/build_params.h"
#include "../shared/build_types.h"
#include "binning.h"
#include "level_share.h"

REEL_INLINE void reduce_large_group(__global const LevelCounters* level,
                                    __global const GroupMap* reduce_map,
                                    __global const Bin* partials,
                                    __global const IdRange* partial_ids, __global Bin* reduced,
                                    __global IdRange* reduced_ids,
                                    __global const StageTask* stage_tasks,
                                    __global const BuildTask* tasks, const BuildParams params) {
    const int item = spread_group(level->reduce_groups); /* level_share.h */
    if (item < 0) return;
    const GroupMap rm = reduce_map[item];
    const int nb = bins_for_count(tasks[stage_tasks[rm.stage_task].task].count, params);
    for (int j = (int)get_local_id(0); j < 3 * nb; j += (int)get_local_size(0)) {
        Bin acc = partials[rm.begin * REEL_BINS3 + j];
        for (int p = rm.begin + 1; p < rm.end; ++p)
            acc = bin_merge(acc, partials[p * REEL_BINS3 + j]);
        reduced[rm.index_in_task * REEL_BINS3 + j] = acc;
    }
    if (get_local_id(0) == 0) {
        IdRange acc = partial_ids[rm.begin];
        for (int p = rm.begin + 1; p < rm.end; ++p) acc = id_range_merge(acc, partial_ids[p]);
        reduced_ids[rm.index_in_task] = acc;
    }
}

#endif
