#ifndef REEL_TRACE_CAMERA_RAY_H
#define REEL_TRACE_CAMERA_RAY_H
/* The primary ray through the centre of cell (i, j) of the samples_x x samples_y stratified
 * grid of pixel (x, y) (DESIGN.md "Rendering (Whitted)"): the pinhole camera of TraceParams,
 * row 0 at the top. whitted.cl and bench/cast.cl share it, so both trace the same rays bit for
 * bit; renderer/bench/embree_anchor.cpp (primary_rays) computes them the same way on the
 * host for Embree. A work-item of either kernel takes the pixel tile_pixel() or, with
 * REEL_PIXEL_SPANS, the pixels pixel_span(), whose rays camera_ray_span() sets up together. */

#include "../shared/trace_types.h"
#include "intersect.h"

/* The pixel of this work-item: one REEL_TRACE_TILE^2 tile per work-group, tiles in rows. It
 * may lie past the image's right or bottom edge (partial tiles). */
REEL_INLINE int2 tile_pixel(const TraceParams* p) {
    const int lid = (int)get_local_id(0), group = (int)get_group_id(0);
    return (int2)((group % p->tiles_x) * REEL_TRACE_TILE + lid % REEL_TRACE_TILE,
                  (group / p->tiles_x) * REEL_TRACE_TILE + lid / REEL_TRACE_TILE);
}

/* The span of this work-item with REEL_PIXEL_SPANS: pixels *x0 .. *x0 + count - 1 of row *y,
 * spans in rows; count is 0 past the image (the launch is rounded up to whole groups). */
REEL_INLINE int pixel_span(const TraceParams* p, int* x0, int* y) {
    const int spans_x = (p->width + REEL_PIXEL_SPAN - 1) / REEL_PIXEL_SPAN;
    const int item = (int)get_global_id(0);
    *y = item / spans_x;
    *x0 = (item % spans_x) * REEL_PIXEL_SPAN;
    return *y < p->height ? min(REEL_PIXEL_SPAN, p->width - *x0) : 0;
}

/* The centre of stratified cell (i, j) within its pixel, x and y side by side: one vector
 * division where the scalar form has two (the same correctly rounded quotients lane by lane). */
REEL_INLINE float2 sample_cell(const TraceParams* p, int i, int j) {
    return (float2)((float)i + 0.5f, (float)j + 0.5f) /
           (float2)((float)p->samples_x, (float)p->samples_y);
}

/* The ray's slot in the cast's output and in primary_rays() (renderer/bench/embree_anchor.cpp):
 * pixel rows top down, pixels left to right, then the pixel's samples row by row. */
REEL_INLINE int primary_ray_index(const TraceParams* p, int x, int y, int i, int j) {
    return (y * p->width + x) * (p->samples_x * p->samples_y) + j * p->samples_x + i;
}

REEL_INLINE Ray camera_ray(const TraceParams* p, int x, int y, int i, int j) {
    const float3 eye = (float3)(p->eye_x, p->eye_y, p->eye_z);
    const float3 forward = (float3)(p->forward_x, p->forward_y, p->forward_z);
    const float3 right = (float3)(p->right_x, p->right_y, p->right_z);
    const float3 up = (float3)(p->up_x, p->up_y, p->up_z);
    const float2 cell = sample_cell(p, i, j);
    const float2 pos = (float2)((float)x, (float)y) + cell;
    const float2 s = 2.0f * pos / (float2)((float)p->width, (float)p->height);
    const float sx = s.x - 1.0f, sy = 1.0f - s.y;
    return make_ray(eye, normalize(forward + sx * right + sy * up));
}

/* camera_ray() and make_ray() for the pixels x0 .. x0 + 7 of row y at once: lane k is pixel
 * x0 + k, computed with the same operations in the same order as the scalar functions (so
 * the same bits; tests/renderer/camera_ray_test.cpp compares them). A ray's set-up is a chain
 * of divisions and a square root that the divider runs one ray at a time; in float8 eight
 * rays share each of them, which made the cast faster (kernels/NOTES.md). */
#if REEL_PIXEL_SPAN != 8
#error "camera_ray_span() computes REEL_PIXEL_SPAN rays as float8"
#endif
REEL_INLINE void camera_ray_span(const TraceParams* p, int x0, int y, int i, int j, Ray* out) {
    const float2 cell = sample_cell(p, i, j);
    const float8 px = convert_float8((int8)(x0) + (int8)(0, 1, 2, 3, 4, 5, 6, 7)) + cell.x;
    const float py = (float)y + cell.y;
    const float8 sx = 2.0f * px / (float8)((float)p->width) - 1.0f;
    const float sy = 1.0f - 2.0f * py / (float)p->height;
    /* forward + sx * right + sy * up, then normalize(): v * (1 / sqrt(dot(v, v))). */
    const float8 vx = ((float8)(p->forward_x) + sx * p->right_x) + sy * p->up_x;
    const float8 vy = ((float8)(p->forward_y) + sx * p->right_y) + sy * p->up_y;
    const float8 vz = ((float8)(p->forward_z) + sx * p->right_z) + sy * p->up_z;
    const float8 inv_length = 1.0f / sqrt(vx * vx + vy * vy + vz * vz);
    const float8 dx = vx * inv_length, dy = vy * inv_length, dz = vz * inv_length;
    /* make_ray(): inverse direction, then the Woop permutation and shear, lane by lane. */
    const float8 ix = 1.0f / dx, iy = 1.0f / dy, iz = 1.0f / dz;
    const float8 ax = fabs(dx), ay = fabs(dy), az = fabs(dz);
    const int8 two = (int8)(2);
    const int8 kz =
        select(select(two, (int8)(1), ay >= az), select(two, (int8)(0), ax >= az), ax >= ay);
    const int8 kx0 = select(kz + 1, (int8)(0), kz == two);
    const int8 ky0 = select(kx0 + 1, (int8)(0), kx0 == two);
    const float8 d_z = select(select(dz, dy, kz == (int8)(1)), dx, kz == (int8)(0));
    const int8 swap = d_z < 0.0f;
    const int8 kx = select(kx0, ky0, swap), ky = select(ky0, kx0, swap);
    const float8 d_x = select(select(dz, dy, kx == (int8)(1)), dx, kx == (int8)(0));
    const float8 d_y = select(select(dz, dy, ky == (int8)(1)), dx, ky == (int8)(0));
    const float8 shear_x = d_x / d_z, shear_y = d_y / d_z;
    const float8 shear_z = select(select(iz, iy, kz == (int8)(1)), ix, kz == (int8)(0));
    /* Lane k out to Ray k. */
    const float8 fields[9] = {dx, dy, dz, ix, iy, iz, shear_x, shear_y, shear_z};
    const int8 axes[3] = {kx, ky, kz};
    float lanes_f[9][8];
    int lanes_k[3][8];
    for (int f = 0; f < 9; ++f) vstore8(fields[f], 0, lanes_f[f]);
    for (int a = 0; a < 3; ++a) vstore8(axes[a], 0, lanes_k[a]);
    const float3 eye = (float3)(p->eye_x, p->eye_y, p->eye_z);
    for (int k = 0; k < 8; ++k) {
        out[k].org = eye;
        out[k].dir = (float3)(lanes_f[0][k], lanes_f[1][k], lanes_f[2][k]);
        out[k].inv_dir = (float3)(lanes_f[3][k], lanes_f[4][k], lanes_f[5][k]);
        out[k].kx = lanes_k[0][k];
        out[k].ky = lanes_k[1][k];
        out[k].kz = lanes_k[2][k];
        out[k].sx = lanes_f[6][k];
        out[k].sy = lanes_f[7][k];
        out[k].sz = lanes_f[8][k];
    }
}

#endif
