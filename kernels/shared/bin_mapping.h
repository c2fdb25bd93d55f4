#ifndef REEL_SHARED_BIN_MAPPING_H
#define REEL_SHARED_BIN_MAPPING_H
/* Centroid -> bin index along one axis, after Embree's BinMapping (heuristic_binning.h):
 * scale = 0.99 * bins / extent keeps the largest centroid inside the last bin, a zero (or
 * so tiny that the scale overflows) extent gives scale 0 and marks the axis invalid, and the
 * index is clamped after truncation. Host and device evaluate exactly these expressions. */

#include "aabb.h"

REEL_INLINE float bin_scale(float lo, float hi, i32 bins) {
    const float extent = hi - lo;
    if (!(extent > 0.0f)) return 0.0f;
    const float scale = ((float)bins * 0.99f) / extent;
    return scale < 3.0e38f ? scale : 0.0f;
}

REEL_INLINE i32 bin_axis_valid(float scale) { return scale > 0.0f; }

/* Whether a node with these axis scales can only split by id, the one case choose_split()
 * reads the node's id range, so binning gathers it only then. With a valid axis there is always
 * an SAH split: the node's extreme centroids land in its first and last bins. */
REEL_INLINE i32 bin_needs_id_range(float scale_x, float scale_y, float scale_z) {
    return !(bin_axis_valid(scale_x) || bin_axis_valid(scale_y) || bin_axis_valid(scale_z));
}

REEL_INLINE i32 bin_index(float centroid, float lo, float scale, i32 bins) {
    const i32 b = (i32)((centroid - lo) * scale);
    return b < 0 ? 0 : (b > bins - 1 ? bins - 1 : b);
}

/* A node's bins on x, y and z in float4 lanes (w 0): where its centroid bounds start and
 * bin_scale() per axis. Every binning pass maps through one (the level stages, the small
 * stage and the binned-cpu builder). */
typedef struct BinMapping {
    f32x4 lo;
    f32x4 scale;
} BinMapping;

REEL_INLINE BinMapping bin_mapping_for(Aabb centroids, i32 nb) {
    BinMapping m;
    m.lo = centroids.lo;
    m.lo.w = 0.0f;
    m.scale.x = bin_scale(centroids.lo.x, centroids.hi.x, nb);
    m.scale.y = bin_scale(centroids.lo.y, centroids.hi.y, nb);
    m.scale.z = bin_scale(centroids.lo.z, centroids.hi.z, nb);
    m.scale.w = 0.0f;
    return m;
}

REEL_INLINE i32 bin_mapping_needs_ids(BinMapping m) {
    return bin_needs_id_range(m.scale.x, m.scale.y, m.scale.z);
}

/* bin_index() on x, y and z at once (w ignored): per lane the same subtraction, product,
 * truncation toward zero and clamp, hence the same bins; on the device one float4 pass.
 * `packed` holds the three 8 bits each, x lowest, as a subtree keeps them for its partition
 * (bins < 256); on the device one narrowing of the lanes, not three extracts and shifts. */
typedef struct BinIndex3 {
    i32 x, y, z;
    u32 packed;
} BinIndex3;

#ifdef REEL_OPENCL_C
/* convert_int4 rounds toward zero, as the scalar cast does; the values are in
 * [0, 0.99 * bins] (or 0 on an invalid axis, scale 0; and on w where lo.w and scale.w are). */
REEL_INLINE int4 bin_index4(f32x4 centroid, f32x4 lo, f32x4 scale, i32 bins) {
    return clamp(convert_int4((centroid - lo) * scale), (int4)(0), (int4)(bins - 1));
}
#endif

REEL_INLINE BinIndex3 bin_index3(f32x4 centroid, f32x4 lo, f32x4 scale, i32 bins) {
    BinIndex3 r;
#ifdef REEL_OPENCL_C
    const int4 b = bin_index4(centroid, lo, scale, bins);
    r.x = b.x;
    r.y = b.y;
    r.z = b.z;
    r.packed = as_uint(convert_uchar4(b)) & 0xFFFFFFu;
#else
    r.x = bin_index(centroid.x, lo.x, scale.x, bins);
    r.y = bin_index(centroid.y, lo.y, scale.y, bins);
    r.z = bin_index(centroid.z, lo.z, scale.z, bins);
    r.packed = (u32)r.x | ((u32)r.y << 8) | ((u32)r.z << 16);
#endif
    return r;
}

#endif
