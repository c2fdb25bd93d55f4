/* How the work-items of one work-group share a contiguous range [begin, end) of items.
 * CPU devices (PoCL) run a group's work-items one after another, so each work-item takes a
 * contiguous chunk, much faster there than GPU-style striding (kernels/NOTES.md). GPUs want
 * neighbouring work-items on neighbouring items (coalesced loads): REEL_STRIDED_LOOPS. */
#ifndef REEL_KERNEL_GROUP_LOOP_H
#define REEL_KERNEL_GROUP_LOOP_H

#ifdef REEL_STRIDED_LOOPS
#define GROUP_LOOP_BEGIN(i, begin, end) \
    for (i32 i = (begin) + (i32)get_local_id(0); i < (end); i += (i32)get_local_size(0)) {
#else
#define GROUP_LOOP_BEGIN(i, begin, end)                                              \
    {                                                                                \
        const i32 group_loop_n_ = (end) - (begin);                                   \
        const i32 group_loop_per_ =                                                  \
            (group_loop_n_ + (i32)get_local_size(0) - 1) / (i32)get_local_size(0);   \
        const i32 group_loop_lo_ = (begin) + (i32)get_local_id(0) * group_loop_per_; \
        const i32 group_loop_hi_ = min((end), group_loop_lo_ + group_loop_per_);     \
        for (i32 i = group_loop_lo_; i < group_loop_hi_; ++i) {
#endif

#ifdef REEL_STRIDED_LOOPS
#define GROUP_LOOP_END }
#else
#define GROUP_LOOP_END \
    }                  \
    }
#endif

#endif
