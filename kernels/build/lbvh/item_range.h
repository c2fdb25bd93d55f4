/* The Morton-order builder's work split: every launch has the same few work-items (the launch
 * shape's), and each takes one contiguous chunk of the launch's items, whatever their number.
 * Counts that the device computed (a level's nodes) need no round trip to size a launch, and
 * CPU devices get the contiguous chunks they run fastest (kernels/NOTES.md). */
#ifndef REEL_KERNEL_LBVH_ITEM_RANGE_H
#define REEL_KERNEL_LBVH_ITEM_RANGE_H

#include "../../shared/cl_compat.h"

typedef struct ItemRange {
    i32 begin, end;
} ItemRange;

/* This work-item's chunk of [begin, begin + count). */
REEL_INLINE ItemRange item_range(const i32 begin, const i32 count) {
    const i32 items = (i32)get_global_size(0);
    const i32 per = (count + items - 1) / items;
    ItemRange r;
    r.begin = begin + min(count, (i32)get_global_id(0) * per);
    r.end = min(begin + count, r.begin + per);
    return r;
}

/* Exclusive prefix sum of values[0, count) in place, by one work-item; returns the total. The
 * arrays it scans have one entry per work-item of a launch (or 256 per work-item, the radix
 * sort's counts), small enough that one serial pass costs less than a second launch. */
REEL_INLINE i32 scan_exclusive_serial(__global i32* values, const i32 count) {
    i32 running = 0;
    for (i32 i = 0; i < count; ++i) {
        const i32 v = values[i];
        values[i] = running;
        running += v;
    }
    return running;
}

#endif
