/* Exclusive scans of one value per work-item over the work-group: Hillis and Steele, log2 of
 * the group size steps, no work-item doing more than its share. Each returns `before` (the sum
 * over the work-items before this one) and `total` (over all of them), by value: PoCL
 * mishandled a private array passed by address across barriers (kernels/NOTES.md). `buf` holds one
 * value per work-item and is free again for the caller on return.
 *
 * Two widths: int2 for a partition's or a subtree placement's pair of counts, int8 for the
 * planning's count records (plan.h packs EmitCounts and PlanCounts into its lanes). OpenCL C
 * has no templates, and a wider scan would cost the partition's per-row scans on a GPU. */
#ifndef REEL_KERNEL_GROUP_SCAN_H
#define REEL_KERNEL_GROUP_SCAN_H

#include "../shared/cl_compat.h"

typedef struct Int2Scan {
    int2 before;
    int2 total;
} Int2Scan;

typedef struct Int8Scan {
    int8 before;
    int8 total;
} Int8Scan;

REEL_INLINE Int2Scan group_scan_int2(__local int2* buf, const int2 v) {
    const int lid = (int)get_local_id(0), size = (int)get_local_size(0);
    buf[lid] = v;
    for (int offset = 1; offset < size; offset <<= 1) {
        barrier(CLK_LOCAL_MEM_FENCE);
        const int2 add = lid >= offset ? buf[lid - offset] : (int2)(0);
        barrier(CLK_LOCAL_MEM_FENCE);
        buf[lid] += add;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    Int2Scan s;
    s.total = buf[size - 1];
    s.before = buf[lid] - v;
    barrier(CLK_LOCAL_MEM_FENCE); /* before the caller reuses buf */
    return s;
}

REEL_INLINE Int8Scan group_scan_int8(__local int8* buf, const int8 v) {
    const int lid = (int)get_local_id(0), size = (int)get_local_size(0);
    buf[lid] = v;
    for (int offset = 1; offset < size; offset <<= 1) {
        barrier(CLK_LOCAL_MEM_FENCE);
        const int8 add = lid >= offset ? buf[lid - offset] : (int8)(0);
        barrier(CLK_LOCAL_MEM_FENCE);
        buf[lid] += add;
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    Int8Scan s;
    s.total = buf[size - 1];
    s.before = buf[lid] - v;
    barrier(CLK_LOCAL_MEM_FENCE); /* before the caller reuses buf */
    return s;
}

#endif
