#ifndef REEL_TRACE_INTERSECT_H
#define REEL_TRACE_INTERSECT_H
/* Watertight ray/triangle intersection: Woop, Benthin and Wald, "Watertight Ray/Triangle
 * Intersection", JCGT 2(1), 2013.
 *
 * The ray is mapped to the +z axis by a permutation (kz = the dominant direction axis, kx and
 * ky the next two, swapped when d[kz] < 0 to keep the winding) and a shear (sx = d[kx]/d[kz],
 * sy = d[ky]/d[kz], sz = 1/d[kz]); the vertices relative to the origin are transformed the same
 * way and the 2-D edge functions U, V, W decide the hit (paper sections 3 and 4).
 *
 * Watertightness: a vertex's transformed coordinates depend only on the vertex and the ray, so
 * two triangles sharing an edge compute that edge's function from identical inputs. With FP
 * contraction off (cl_compat.h: no fma) a*b - c*d is exactly -(c*d - a*b), so the shared edge
 * gets exactly opposite values in the two triangles and a ray cannot slip between them.
 * The paper re-evaluates U, V, W in double when one of them is exactly 0.0; OpenCL 1.2 has no
 * guaranteed fp64, so this is the paper's single-precision variant: 0.0 counts as inside
 * (the test below only rejects a *strict* sign mix), which is conservative: a ray exactly on a
 * shared edge hits both triangles, and the closest-hit logic picks one. What is lost is only
 * the exact tie-break, never a hit.
 */

#include "../shared/primitive.h"

typedef struct Ray {
    float3 org, dir;
    float3 inv_dir; /* 1 / dir per component, +-inf for zero components (traverse.h) */
    int kx, ky, kz;
    float sx, sy, sz;
} Ray;

typedef struct Hit {
    float t;
    float b0, b1, b2; /* barycentric weights of v0, v1, v2 */
    i32 prim;         /* triangle index, -1 on a miss */
} Hit;

REEL_INLINE Ray make_ray(float3 org, float3 dir) {
    Ray r;
    r.org = org;
    r.dir = dir;
    r.inv_dir = (float3)(1.0f) / dir;
    const float3 a = fabs(dir);
    const int kz = (a.x >= a.y) ? ((a.x >= a.z) ? 0 : 2) : ((a.y >= a.z) ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    const float dz = kz == 0 ? dir.x : (kz == 1 ? dir.y : dir.z);
    if (dz < 0.0f) {
        const int k = kx;
        kx = ky;
        ky = k;
    }
    const float dx = kx == 0 ? dir.x : (kx == 1 ? dir.y : dir.z);
    const float dy = ky == 0 ? dir.x : (ky == 1 ? dir.y : dir.z);
    /* One vector division for the shear (the same quotients as dx / dz, dy / dz) and 1 / dz
     * taken from inv_dir: the set-up of every ray waits on the divider. */
    const float2 s = (float2)(dx, dy) / (float2)(dz);
    const float sx = s.x, sy = s.y;
    const float sz = kz == 0 ? r.inv_dir.x : (kz == 1 ? r.inv_dir.y : r.inv_dir.z);
    r.kx = kx;
    r.ky = ky;
    r.kz = kz;
    r.sx = sx;
    r.sy = sy;
    r.sz = sz;
    return r;
}

/* Transformed x, y, z of a vertex relative to the ray origin (paper, figure 4). */
REEL_INLINE float3 shear_vertex(const Ray* r, float3 v) {
    const float3 p = v - r->org;
    const float px = r->kx == 0 ? p.x : (r->kx == 1 ? p.y : p.z);
    const float py = r->ky == 0 ? p.x : (r->ky == 1 ? p.y : p.z);
    const float pz = r->kz == 0 ? p.x : (r->kz == 1 ? p.y : p.z);
    return (float3)(px - r->sx * pz, py - r->sy * pz, r->sz * pz);
}

/* Updates *hit when the ray meets triangle `prim` at 0 < t < hit->t. Returns 1 on a hit. */
REEL_INLINE int intersect_triangle(const Ray* r, Triangle tri, i32 prim, Hit* hit) {
    const float3 a = shear_vertex(r, tri.v0.xyz);
    const float3 b = shear_vertex(r, tri.v1.xyz);
    const float3 c = shear_vertex(r, tri.v2.xyz);
    const float u = c.x * b.y - c.y * b.x;
    const float v = a.x * c.y - a.y * c.x;
    const float w = b.x * a.y - b.y * a.x;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return 0;
    const float det = u + v + w;
    if (det == 0.0f) return 0;
    const float t_scaled = u * a.z + v * b.z + w * c.z;
    /* Compare before dividing (paper, section 4): t = t_scaled / det must be in (0, hit->t). */
    const float sign = det < 0.0f ? -1.0f : 1.0f;
    if (t_scaled * sign <= 0.0f || t_scaled * sign > hit->t * (det * sign)) return 0;
    const float inv_det = 1.0f / det;
    const float t = t_scaled * inv_det;
    if (!(t < hit->t)) return 0;
    hit->t = t;
    hit->b0 = u * inv_det;
    hit->b1 = v * inv_det;
    hit->b2 = w * inv_det;
    hit->prim = prim;
    return 1;
}

#endif
