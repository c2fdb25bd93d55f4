/* A stable LSD radix sort of the (code, id) pairs, 8 bits of the code a pass, three launches a
 * pass:
 *  radix_count    each work-item counts the digits of its chunk;
 *  radix_offsets  one work-item turns the counts, digit-major, into where each work-item's
 *                 pairs of each digit start;
 *  radix_scatter  each work-item moves its chunk's pairs there, in order; the last pass also
 *                 writes the ids alone, the tree's index array.
 * A pair is one ulong, code high and id low, so a pass moves one stream per digit, not two.
 * Each work-item keeps its 256 counters in private memory and walks its chunk in order, so the
 * sort is stable and its result does not depend on the device or its scheduling. */
#ifndef REEL_KERNEL_LBVH_RADIX_SORT_H
#define REEL_KERNEL_LBVH_RADIX_SORT_H

#include "../../shared/lbvh_types.h"
#include "item_range.h"

/* The digit at bit `shift` of the pair's code. */
REEL_INLINE u32 radix_digit(const ulong pair, const i32 shift) {
    return (u32)(pair >> (32 + shift)) & (REEL_RADIX_DIGITS - 1);
}

/* counts[digit * items + item]: this work-item's pairs with that digit. */
REEL_INLINE void radix_count_item(const i32 n, __global const ulong* pairs, const i32 shift,
                                  __global i32* counts) {
    i32 histogram[REEL_RADIX_DIGITS];
    for (i32 d = 0; d < REEL_RADIX_DIGITS; ++d) histogram[d] = 0;
    const ItemRange r = item_range(0, n);
    for (i32 i = r.begin; i < r.end; ++i) ++histogram[radix_digit(pairs[i], shift)];
    const i32 items = (i32)get_global_size(0), item = (i32)get_global_id(0);
    for (i32 d = 0; d < REEL_RADIX_DIGITS; ++d) counts[d * items + item] = histogram[d];
}

REEL_INLINE void radix_offsets_item(__global i32* counts, const i32 items) {
    if (get_global_id(0) == 0) scan_exclusive_serial(counts, REEL_RADIX_DIGITS * items);
}

/* ids_out is written when `last` is set. */
REEL_INLINE void radix_scatter_item(const i32 n, __global const ulong* pairs_in, const i32 shift,
                                    __global const i32* offsets, __global ulong* pairs_out,
                                    const i32 last, __global i32* ids_out) {
    const i32 items = (i32)get_global_size(0), item = (i32)get_global_id(0);
    i32 next[REEL_RADIX_DIGITS];
    for (i32 d = 0; d < REEL_RADIX_DIGITS; ++d) next[d] = offsets[d * items + item];
    const ItemRange r = item_range(0, n);
    for (i32 i = r.begin; i < r.end; ++i) {
        const ulong pair = pairs_in[i];
        const i32 to = next[radix_digit(pair, shift)]++;
        pairs_out[to] = pair;
        if (last) ids_out[to] = (i32)(u32)pair;
    }
}

#endif
