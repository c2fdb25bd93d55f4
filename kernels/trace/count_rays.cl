/* Sums the trace kernel's per-work-item ray counters (uint4: primary, shadow, secondary,
 * overflow) into four 64-bit totals. One work-group of REEL_TRACE_WG items: each sums a
 * contiguous chunk (POCL_NOTES.md: chunked loops beat strided ones on CPUs), then item 0 adds
 * the partial sums in item order. Integer sums: exact and deterministic. */

#include "../shared/trace_types.h"

__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void count_rays(
    __global const uint4* counts, int n, __global ulong* totals) {
    __local ulong partial[REEL_COUNTER_COUNT][REEL_TRACE_WG];
    const int lid = (int)get_local_id(0);
    const int per = (n + REEL_TRACE_WG - 1) / REEL_TRACE_WG;
    const int begin = min(n, lid * per), end = min(n, begin + per);
    ulong p = 0, s = 0, r = 0, o = 0;
    for (int i = begin; i < end; ++i) {
        const uint4 c = counts[i];
        p += c.x;
        s += c.y;
        r += c.z;
        o += c.w;
    }
    partial[REEL_COUNTER_PRIMARY][lid] = p;
    partial[REEL_COUNTER_SHADOW][lid] = s;
    partial[REEL_COUNTER_SECONDARY][lid] = r;
    partial[REEL_COUNTER_OVERFLOW][lid] = o;
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lid < REEL_COUNTER_COUNT) {
        ulong sum = 0;
        for (int k = 0; k < REEL_TRACE_WG; ++k) sum += partial[lid][k];
        totals[lid] = sum;
    }
}
