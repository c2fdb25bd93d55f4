#ifndef REEL_TRACE_TEXTURE_H
#define REEL_TRACE_TEXTURE_H
/* Bilinear baseColor lookup with repeat or clamp-to-edge per axis (glTF sampler wrapS/wrapT).
 * Texel centres sit at (i + 0.5) / width; row 0 is v = 0 (the top of the image). */

#include "../shared/trace_types.h"

/* Texel column or row for a coordinate in [0, 1] (repeat) or clamped (clamp), with the
 * bilinear weight of the second texel. */
REEL_INLINE float texel_coordinate(float s, int size, int repeat, int* i0, int* i1) {
    const float wrapped = repeat ? s - floor(s) : clamp(s, 0.0f, 1.0f);
    const float x = wrapped * (float)size - 0.5f;
    const float x0 = floor(x);
    int a = (int)x0, b = a + 1;
    if (repeat) {
        a = a < 0 ? a + size : (a >= size ? a - size : a);
        b = b < 0 ? b + size : (b >= size ? b - size : b);
    } else {
        a = clamp(a, 0, size - 1);
        b = clamp(b, 0, size - 1);
    }
    *i0 = a;
    *i1 = b;
    return x - x0;
}

REEL_INLINE float4 sample_texture(__global const TextureInfo* textures,
                                  __global const float4* texels, int index, float u, float v) {
    const TextureInfo t = textures[index];
    int x0, x1, y0, y1;
    const float fx = texel_coordinate(u, t.width, (t.flags & REEL_TEXTURE_REPEAT_S) != 0, &x0, &x1);
    const float fy =
        texel_coordinate(v, t.height, (t.flags & REEL_TEXTURE_REPEAT_T) != 0, &y0, &y1);
    __global const float4* row0 = texels + t.first_texel + y0 * t.width;
    __global const float4* row1 = texels + t.first_texel + y1 * t.width;
    const float4 top = mix(row0[x0], row0[x1], fx);
    const float4 bottom = mix(row1[x0], row1[x1], fx);
    return mix(top, bottom, fy);
}

#endif
