#ifndef REEL_SHARED_TRACE_TYPES_H
#define REEL_SHARED_TRACE_TYPES_H
/* What the Whitted kernel (kernels/trace/whitted.cl) reads besides the BVH and the triangle
 * soup: materials, lights, texture records and the per-frame parameters. Filled on the host
 * by renderer/trace/scene_upload.cpp, the only place that converts from the glm scene model. */

#include "cl_compat.h"

/* TraceLight::type */
#define REEL_LIGHT_POINT 0u
#define REEL_LIGHT_SPOT 1u
#define REEL_LIGHT_DIRECTIONAL 2u

/* TextureInfo::flags: repeat along s (u) / t (v); clamp to edge when the bit is clear. */
#define REEL_TEXTURE_REPEAT_S 1u
#define REEL_TEXTURE_REPEAT_T 2u

/* One work-group shades one 8 x 8 pixel tile: neighbouring rays traverse the same nodes on
 * GPUs, and on PoCL one fixed local size means one JIT (kernels/NOTES.md). */
#define REEL_TRACE_TILE 8
#define REEL_TRACE_WG 64

/* With REEL_PIXEL_SPANS (PixelMapping::spans, renderer/trace/scene_upload.h) a trace work-item takes a
 * span of this many adjacent pixels of a row, whose primary rays it sets up together in
 * float8 arithmetic (camera_ray_span). */
#define REEL_PIXEL_SPAN 8

/* Trace counters: one uint8 per work-item from whitted.cl (the last two lanes unused), summed
 * into REEL_COUNTER_COUNT 64-bit totals by count_rays.cl. Integer sums: exact, deterministic,
 * no atomics. The work counts stay 0 unless the program is the counting variant
 * (REEL_COUNT_WORK, kernels/trace/traverse.h). */
#define REEL_COUNTER_PRIMARY 0
#define REEL_COUNTER_SHADOW 1
#define REEL_COUNTER_SECONDARY 2
#define REEL_COUNTER_OVERFLOW 3       /* traversal stack overflows (must stay 0) */
#define REEL_COUNTER_NODE_VISITS 4    /* wide nodes fetched, all rays */
#define REEL_COUNTER_TRIANGLE_TESTS 5 /* ray/triangle tests, all rays */
#define REEL_COUNTER_COUNT 6
#define REEL_COUNTER_LANES 8 /* per work-item record: a uint8 */

/* A ray whose weight falls below this (every channel) is not traced: it could change the
 * pixel by less than 1e-4 of the radiance it would gather. Both tracers apply it. */
#define REEL_MIN_RAY_WEIGHT 1e-4f

typedef struct TraceMaterial {
    float base_r, base_g, base_b; /* linear albedo */
    i32 texture;                  /* TextureInfo index, or -1 (also when the scene has no UVs) */
    float emission_r, emission_g, emission_b; /* emitted radiance */
    float specular;                           /* Blinn-Phong weight, 0 = none */
    float shininess;                          /* Blinn-Phong exponent */
    float mirror;                             /* perfect mirror weight, 0..1 */
    float transmission;                       /* dielectric weight, 0..1 */
    float ior;                                /* index of refraction inside the surface */
} TraceMaterial;

typedef struct TraceLight {
    float pos_x, pos_y, pos_z; /* world space (point, spot) */
    u32 type;                  /* REEL_LIGHT_* */
    float dir_x, dir_y, dir_z; /* unit vector, the way the light travels (spot, directional) */
    float intensity;           /* point/spot: candela; directional: lux */
    float color_r, color_g, color_b;
    float cos_outer; /* spot: cos(outer cone angle); zero light outside */
    float cos_inner; /* spot: cos(inner cone angle); full light inside */
    u32 pad0, pad1, pad2;
} TraceLight;

/* A texture's texels live in one shared RGBA float array, row 0 at the top (v = 0). */
typedef struct TextureInfo {
    i32 width, height;
    i32 first_texel; /* index of texel (0, 0) in the texel array */
    u32 flags;       /* REEL_TEXTURE_REPEAT_* */
} TextureInfo;

/* Pinhole camera and frame settings. The primary ray through image point (x, y) in pixels,
 * row 0 at the top, is normalize(forward + sx * right + sy * up) with sx = 2x/width - 1 and
 * sy = 1 - 2y/height; right and up are pre-scaled by aspect * tan(fov_y/2) and tan(fov_y/2).
 * Kernels take it by value. rusticl's llvmpipe warns "Treating load_kernel_arg in control
 * flow as uniform" when a field is read after a branch that work-items take differently
 * (whitted.cl's `if (inside)`): harmless, since an argument is one value for all work-items
 * and every field is read at a constant offset (kernels/NOTES.md). */
typedef struct TraceParams {
    float eye_x, eye_y, eye_z;
    i32 width;
    float right_x, right_y, right_z;
    i32 height;
    float up_x, up_y, up_z;
    i32 samples_x; /* stratified grid: samples_x * samples_y = spp */
    float forward_x, forward_y, forward_z;
    i32 samples_y;
    float background_r, background_g, background_b;
    float ambient; /* ambient radiance factor, times albedo */
    i32 max_depth; /* secondary bounces after the primary hit */
    i32 light_count;
    i32 tiles_x;        /* image tiles of REEL_TRACE_TILE^2 pixels per row */
    i32 triangle_count; /* 0: every ray misses (the BVH is empty) */
} TraceParams;

REEL_STATIC_ASSERT(sizeof(TraceMaterial) == 48, trace_material_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(TraceLight) == 64, trace_light_is_64_bytes);
REEL_STATIC_ASSERT(sizeof(TextureInfo) == 16, texture_info_is_16_bytes);
REEL_STATIC_ASSERT(sizeof(TraceParams) == 96, trace_params_is_96_bytes);

#endif
