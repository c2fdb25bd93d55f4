/* Exclusive scan of one value per work-item over the work-group: Hillis and Steele, log2 of
 * the group size steps, no work-item doing more than its share. REEL_DEFINE_GROUP_SCAN(name,
 * Result, T) defines the struct Result (before: the sum over the work-items before this one;
 * total: over all of them) and `Result name(__local T* buf, T v)`, for a buffer of one T per
 * work-item, which it leaves free for the caller. The result comes back by value: PoCL 3.1
 * mishandled a private array passed by address across barriers (partition.cl). */
#ifndef REEL_KERNEL_GROUP_SCAN_H
#define REEL_KERNEL_GROUP_SCAN_H

#define REEL_DEFINE_GROUP_SCAN(name, Result, T)                          \
    typedef struct Result {                                              \
        T before;                                                        \
        T total;                                                         \
    } Result;                                                            \
                                                                         \
    REEL_INLINE Result name(__local T* buf, const T v) {                 \
        const int lid = (int)get_local_id(0);                            \
        const int size = (int)get_local_size(0);                         \
        buf[lid] = v;                                                    \
        for (int offset = 1; offset < size; offset <<= 1) {              \
            barrier(CLK_LOCAL_MEM_FENCE);                                \
            const T add = lid >= offset ? buf[lid - offset] : (T)(0);    \
            barrier(CLK_LOCAL_MEM_FENCE);                                \
            buf[lid] += add;                                             \
        }                                                                \
        barrier(CLK_LOCAL_MEM_FENCE);                                    \
        Result s;                                                        \
        s.total = buf[size - 1];                                         \
        s.before = buf[lid] - v;                                         \
        barrier(CLK_LOCAL_MEM_FENCE); /* before the caller reuses buf */ \
        return s;                                                        \
    }

#endif
