/* bin_large / bin_medium: the binning pass of the large and medium stages. Each work-group
 * bins one slice of one node (the group map says which) and writes its partial bins; the
 * cross-group merge follows in reduce_bins.cl (large) or split.cl (both). Each triangle's bin
 * on the three axes is kept in bin_of (by index position), so that the partition knows each
 * side without gathering the box again. */

#define REEL_DEFINE_BIN_KERNEL(name)                                                       \
    __kernel __attribute__((reqd_work_group_size(REEL_WG_LM, 1, 1))) void name(            \
        const int group_offset, __global const GroupMap* groups,                           \
        __global const StageTask* stage_tasks, __global const BuildTask* tasks,            \
        __global const Aabb* boxes, __global const int* indices, __global Bin* partials,   \
        __global BinHeader* partial_ids, __global uchar4* bin_of, __global int* wi_counts, \
        const BuildParams params) {                                                        \
        __local Bin scratch[REEL_BIN_ROWS(REEL_WG_LM) * REEL_BINS3];                       \
        __local BinHeader ids[REEL_WG_LM];                                                 \
        const int g = group_offset + (int)get_group_id(0);                                 \
        const GroupMap gm = groups[g];                                                     \
        const BuildTask t = tasks[stage_tasks[gm.stage_task].task];                        \
        const int nb = bins_for_count(t.count, params);                                    \
        bin_group_share(boxes, indices, gm.begin, gm.end, nb, scratch, ids,                \
                        bin_mapping_for(t.centroids, nb), bin_of,                          \
                        wi_counts + work_item_counts_at(g));                               \
        for (int j = (int)get_local_id(0); j < 3 * nb; j += REEL_WG_LM)                    \
            partials[g * REEL_BINS3 + j] = scratch[j];                                     \
        if (get_local_id(0) == 0) partial_ids[g] = ids[0];                                 \
    }

REEL_DEFINE_BIN_KERNEL(bin_large)
REEL_DEFINE_BIN_KERNEL(bin_medium)
