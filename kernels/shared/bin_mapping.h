#ifndef REEL_SHARED_BIN_MAPPING_H
#define REEL_SHARED_BIN_MAPPING_H
/* Centroid -> bin index along one axis, after Embree's BinMapping (heuristic_binning.h):
 * scale = 0.99 * bins / extent keeps the largest centroid inside the last bin, a zero (or
 * so tiny that the scale overflows) extent gives scale 0 and marks the axis invalid, and the
 * index is clamped after truncation. Host and device evaluate exactly these expressions. */

#include "cl_compat.h"

REEL_INLINE float bin_scale(float lo, float hi, i32 bins) {
    const float extent = hi - lo;
    if (!(extent > 0.0f)) return 0.0f;
    const float scale = ((float)bins * 0.99f) / extent;
    return scale < 3.0e38f ? scale : 0.0f;
}

REEL_INLINE i32 bin_axis_valid(float scale) { return scale > 0.0f; }

REEL_INLINE i32 bin_index(float centroid, float lo, float scale, i32 bins) {
    const i32 b = (i32)((centroid - lo) * scale);
    return b < 0 ? 0 : (b > bins - 1 ? bins - 1 : b);
}

#endif
