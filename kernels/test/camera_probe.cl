/* Compares camera_ray_span() with camera_ray() bit for bit (tests/renderer/camera_ray_test.cpp):
 * one work-item per span of REEL_PIXEL_SPAN pixels and per sample, as bench/cast.cl takes them;
 * mismatches[item] = the number of rays of its span whose fields differ in any bit. */
#include "../shared/trace_types.h"
#include "../trace/camera_ray.h"

REEL_INLINE int same_bits(float a, float b) { return as_int(a) == as_int(b); }

REEL_INLINE int same_ray(const Ray* a, const Ray* b) {
    return same_bits(a->org.x, b->org.x) && same_bits(a->org.y, b->org.y) &&
           same_bits(a->org.z, b->org.z) && same_bits(a->dir.x, b->dir.x) &&
           same_bits(a->dir.y, b->dir.y) && same_bits(a->dir.z, b->dir.z) &&
           same_bits(a->inv_dir.x, b->inv_dir.x) && same_bits(a->inv_dir.y, b->inv_dir.y) &&
           same_bits(a->inv_dir.z, b->inv_dir.z) && a->kx == b->kx && a->ky == b->ky &&
           a->kz == b->kz && same_bits(a->sx, b->sx) && same_bits(a->sy, b->sy) &&
           same_bits(a->sz, b->sz);
}

__kernel void camera_probe(TraceParams params, __global int* mismatches) {
    const int spans_x = (params.width + REEL_PIXEL_SPAN - 1) / REEL_PIXEL_SPAN;
    const int spp = params.samples_x * params.samples_y;
    const int item = (int)get_global_id(0);
    const int sample = item % spp, span = item / spp;
    const int i = sample % params.samples_x, j = sample / params.samples_x;
    const int y = span / spans_x, x0 = (span % spans_x) * REEL_PIXEL_SPAN;
    if (y >= params.height) return;
    Ray rays[REEL_PIXEL_SPAN];
    camera_ray_span(&params, x0, y, i, j, rays);
    int bad = 0;
    for (int k = 0; k < REEL_PIXEL_SPAN && x0 + k < params.width; ++k) {
        const Ray r = camera_ray(&params, x0 + k, y, i, j);
        bad += !same_ray(&r, &rays[k]);
    }
    mismatches[item] = bad;
}
