/* Sums the trace kernel's per-work-item counters (uint8, REEL_COUNTER_* lanes: rays by kind,
 * overflow, node visits, triangle tests) into REEL_COUNTER_COUNT 64-bit totals. One work-group
 * of REEL_TRACE_WG items: each sums a contiguous chunk (chunked loops beat strided ones on
 * CPUs: kernels/NOTES.md), then item k < REEL_COUNTER_COUNT adds the partial sums of counter k in
 * item order. Integer sums: exact and deterministic. */

#include "../shared/trace_types.h"

__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void count_rays(
    __global const uint* counts, int n, __global ulong* totals) {
    __local ulong partial[REEL_COUNTER_COUNT][REEL_TRACE_WG];
    const int lid = (int)get_local_id(0);
    const int per = (n + REEL_TRACE_WG - 1) / REEL_TRACE_WG;
    const int begin = min(n, lid * per), end = min(n, begin + per);
    ulong sums[REEL_COUNTER_COUNT];
    for (int k = 0; k < REEL_COUNTER_COUNT; ++k) sums[k] = 0;
    for (int i = begin; i < end; ++i)
        for (int k = 0; k < REEL_COUNTER_COUNT; ++k) sums[k] += counts[i * REEL_COUNTER_LANES + k];
    for (int k = 0; k < REEL_COUNTER_COUNT; ++k) partial[k][lid] = sums[k];
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid < REEL_COUNTER_COUNT) {
        ulong sum = 0;
        for (int w = 0; w < REEL_TRACE_WG; ++w) sum += partial[lid][w];
        totals[lid] = sum;
    }
}
