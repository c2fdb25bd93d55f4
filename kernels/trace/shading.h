#ifndef REEL_TRACE_SHADING_H
#define REEL_TRACE_SHADING_H
/* The Whitted shading model, shared word for word with renderer/trace/reference_tracer.cpp (which
 * implements it independently, in double precision):
 *
 *   t = transmission, m = mirror, a = base colour (times the texture when there is one)
 *   diffuse weight  kd = (1 - t)(1 - m)
 *   radiance        = emission + kd * ambient * a
 *                   + sum over lights of  V * E * (kd * a / pi + specular * max(N.H, 0)^shininess)
 *                   + reflection * w_r + refraction * w_t           (while depth < max_depth)
 *   E: point  intensity / d^2 * max(N.L, 0);  spot: the same times smoothstep(cos_outer,
 *      cos_inner, cos angle to the axis);  directional: intensity * max(N.L, 0); times colour.
 *   V: 1 unless a shadow ray towards the light hits anything (every surface, glass included,
 *      casts a shadow: Whitted's model, no caustics).
 *   w_r = (1 - t) m a + t F   (mirror: tinted by the base colour, glTF metallic style)
 *   w_t = t (1 - F) a         (transmission tinted by the base colour, glTF transmission style)
 *   F: exact unpolarised Fresnel reflectance of a dielectric, 1 under total internal reflection.
 * A ray enters a dielectric when it hits the front side of the geometric normal (the triangle's
 * winding, v0 v1 v2 counter-clockwise) and leaves it through the back; eta = 1/ior entering,
 * ior leaving. N is the shading normal (interpolated vertex normals when the scene has them,
 * else geometric), flipped together with the geometric normal to face the incoming ray. */

#include "../shared/trace_types.h"
#include "intersect.h"
#include "offset_ray.h"
#include "traverse.h"
#ifdef REEL_HAS_TEXTURES
#include "texture.h"
#endif

#define REEL_INV_PI 0.318309886f

typedef struct SceneShading {
    __global const u32* material_ids;
    __global const TraceMaterial* materials;
    __global const TraceLight* lights;
    __global const float* normals; /* 9 floats per triangle (REEL_HAS_NORMALS) */
    __global const float* uvs;     /* 6 floats per triangle (REEL_HAS_TEXTURES) */
    __global const TextureInfo* textures;
    __global const float4* texels;
    i32 light_count;
} SceneShading;

typedef struct Surface {
    float3 p;     /* hit point from the barycentrics */
    float3 ng;    /* unit geometric normal, facing the incoming ray */
    float3 ns;    /* unit shading normal, flipped like ng */
    float offset; /* how far secondary rays start off the surface (offset_ray.h), world units */
    int entering; /* the ray hit the front side (dielectrics) */
    TraceMaterial m;
    float3 albedo;
} Surface;

REEL_INLINE Surface make_surface(const SceneShading* s, Triangle tri, const Ray* r, Hit h) {
    Surface out;
    const float3 v0 = tri.v0.xyz, v1 = tri.v1.xyz, v2 = tri.v2.xyz;
    const float3 e1 = v1 - v0, e2 = v2 - v0;
    /* Relative to v0, not b0 v0 + b1 v1 + b2 v2: whatever the barycentrics' rounding, the point
     * stays on the triangle's plane up to the last addition's half ULP, where the weighted sum
     * of three vertices would be off by ULPs of the vertex coordinates (offset_ray.h). */
    out.p = v0 + (h.b1 * e1 + h.b2 * e2);
    const float3 ng = normalize(cross(e1, e2));
    out.offset = offset_distance(out.p, ng, v0, v1, v2);
    out.entering = dot(r->dir, ng) < 0.0f;
    const float flip = out.entering ? 1.0f : -1.0f;
    out.ng = flip * ng;
    out.ns = out.ng;
#ifdef REEL_HAS_NORMALS
    {
        __global const float* n = s->normals + 9 * h.prim;
        const float3 interpolated = h.b0 * vload3(0, n) + h.b1 * vload3(1, n) + h.b2 * vload3(2, n);
        const float len = length(interpolated);
        /* Zero or broken vertex normals fall back to the geometric normal. */
        if (len > 0.0f && isfinite(len)) out.ns = flip * (interpolated / len);
    }
#endif
    out.m = s->materials[s->material_ids[h.prim]];
    out.albedo = (float3)(out.m.base_r, out.m.base_g, out.m.base_b);
#ifdef REEL_HAS_TEXTURES
    if (out.m.texture >= 0) {
        __global const float* uv = s->uvs + 6 * h.prim;
        const float u = h.b0 * uv[0] + h.b1 * uv[2] + h.b2 * uv[4];
        const float v = h.b0 * uv[1] + h.b1 * uv[3] + h.b2 * uv[5];
        out.albedo *= sample_texture(s->textures, s->texels, out.m.texture, u, v).xyz;
    }
#endif
    return out;
}

/* Exact Fresnel reflectance for unpolarised light; eta = n_incident / n_transmitted. Returns 1
 * under total internal reflection; *cos_t is the cosine of the refracted ray otherwise. */
REEL_INLINE float fresnel_dielectric(float cos_i, float eta, float* cos_t) {
    const float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
    if (sin2_t >= 1.0f) {
        *cos_t = 0.0f;
        return 1.0f;
    }
    const float ct = sqrt(1.0f - sin2_t);
    *cos_t = ct;
    const float rs = (eta * cos_i - ct) / (eta * cos_i + ct);
    const float rp = (cos_i - eta * ct) / (cos_i + eta * ct);
    return 0.5f * (rs * rs + rp * rp);
}

#endif
