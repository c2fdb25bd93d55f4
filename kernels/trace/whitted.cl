/* Whitted ray tracing (DESIGN.md "Rendering (Whitted)"): one work-item per pixel of an 8 x 8
 * tile per work-group, or with REEL_PIXEL_SPANS per span of eight pixels of a row (see the
 * kernel below), a deterministic stratified grid of samples_x * samples_y samples per pixel
 * at the cell centres, averaged (box filter). The shading model is in shading.h.
 *
 * Recursion is unrolled into a private stack of pending rays (origin, direction, weight,
 * depth). A hit at depth d < max_depth pushes at most two children (the reflection, with the
 * mirror and the Fresnel-reflected parts merged since they share the direction, and the
 * refraction). Depth-first, the stack then holds at most one deferred sibling per depth plus
 * the two fresh children, so REEL_RAY_STACK = max_depth + 1 entries always suffice (set by the
 * host; 1 when the frame has neither mirrors nor dielectrics, which spawn no secondary rays).
 *
 * Feature switches (renderer/trace/scene_upload.cpp decides them per frame): REEL_HAS_NORMALS,
 * REEL_HAS_TEXTURES, REEL_HAS_MIRROR, REEL_HAS_REFRACTION, REEL_HAS_SPECULAR,
 * REEL_HAS_EMISSION, REEL_HAS_POINT, REEL_HAS_SPOT, REEL_HAS_DIRECTIONAL. `nodes` is the
 * 8-wide trace-time layout that traverse.h walks, `binary_nodes` the builder's tree (for the
 * leaves of more than REEL_WIDE_INLINE_COUNT triangles, kernels/shared/wide_node.h). */

#include "../shared/trace_types.h"
#include "camera_ray.h"
#include "lights.h"
#include "shading.h"

#if defined(REEL_HAS_MIRROR) || defined(REEL_HAS_REFRACTION)
#define REEL_HAS_SECONDARY
#ifndef REEL_RAY_STACK
#error "REEL_RAY_STACK (max_depth + 1) must be defined when secondary rays exist"
#endif
#else
#undef REEL_RAY_STACK
#define REEL_RAY_STACK 1
#endif

REEL_INLINE float max3(float3 v) { return fmax(fmax(v.x, v.y), v.z); }

typedef struct RayStack {
    float3 org[REEL_RAY_STACK], dir[REEL_RAY_STACK], weight[REEL_RAY_STACK];
    int depth[REEL_RAY_STACK];
    int size;
} RayStack;

REEL_INLINE void push_ray(RayStack* st, float3 org, float3 dir, float3 weight, int depth,
                          TraversalCounters* counters) {
    if (st->size == REEL_RAY_STACK) {
        counters->overflow = 1; /* impossible by the bound above; reported, never silent */
        return;
    }
    st->org[st->size] = org;
    st->dir[st->size] = dir;
    st->weight[st->size] = weight;
    st->depth[st->size] = depth;
    ++st->size;
}

/* Radiance along one primary ray: the whole Whitted ray tree. *coverage gains 1 if the
 * primary ray hit geometry (alpha is the covered fraction of the samples). */
REEL_INLINE float3 trace_sample(const SceneGeometry* g, const SceneShading* s,
                                const TraceParams* params, const Ray* primary, float* coverage,
                                int* shadow_rays, int* secondary_rays,
                                TraversalCounters* counters) {
    const float3 background =
        (float3)(params->background_r, params->background_g, params->background_b);
    float3 colour = (float3)(0.0f);
    RayStack st;
    st.size = 0;
    push_ray(&st, primary->org, primary->dir, (float3)(1.0f), 0, counters);
    int first = 1;
    while (st.size > 0) {
        --st.size;
        const Ray ray = first ? *primary : make_ray(st.org[st.size], st.dir[st.size]);
        first = 0;
        const float3 w = st.weight[st.size];
        const int depth = st.depth[st.size];
        const Hit hit = closest_hit(g, &ray, INFINITY, counters);
        if (hit.prim < 0) {
            colour += w * background;
            continue;
        }
        if (depth == 0) *coverage += 1.0f;
        const Surface sf = make_surface(s, g->triangles[hit.prim], &ray, hit);
#ifdef REEL_HAS_REFRACTION
        const float trans = sf.m.transmission;
#else
        const float trans = 0.0f;
#endif
#ifdef REEL_HAS_MIRROR
        const float mirror = sf.m.mirror;
#else
        const float mirror = 0.0f;
#endif
        const float kd = (1.0f - trans) * (1.0f - mirror);
        float3 radiance = (kd * params->ambient) * sf.albedo +
                          direct_light(g, s, &sf, ray.dir, kd, shadow_rays, counters);
#ifdef REEL_HAS_EMISSION
        radiance += (float3)(sf.m.emission_r, sf.m.emission_g, sf.m.emission_b);
#endif
        colour += w * radiance;
#ifdef REEL_HAS_SECONDARY
        if (depth >= params->max_depth) continue;
        float3 w_reflect = ((1.0f - trans) * mirror) * sf.albedo;
#ifdef REEL_HAS_REFRACTION
        if (trans > 0.0f) {
            const float eta = sf.entering ? 1.0f / sf.m.ior : sf.m.ior;
            const float cos_i = clamp(-dot(ray.dir, sf.ns), 0.0f, 1.0f);
            float cos_t;
            const float f = fresnel_dielectric(cos_i, eta, &cos_t);
            w_reflect += trans * f;
            const float3 w_refract = w * ((trans * (1.0f - f)) * sf.albedo);
            if (f < 1.0f && max3(w_refract) >= REEL_MIN_RAY_WEIGHT) {
                const float3 t_dir = normalize(eta * ray.dir + (eta * cos_i - cos_t) * sf.ns);
                const float3 n_out = dot(t_dir, sf.ng) >= 0.0f ? sf.ng : -sf.ng;
                push_ray(&st, offset_ray(sf.p, n_out, sf.offset), t_dir, w_refract, depth + 1,
                         counters);
                ++*secondary_rays;
            }
        }
#endif
        w_reflect *= w;
        if (max3(w_reflect) >= REEL_MIN_RAY_WEIGHT) {
            const float3 r_dir = ray.dir - (2.0f * dot(ray.dir, sf.ns)) * sf.ns;
            const float3 n_out = dot(r_dir, sf.ng) >= 0.0f ? sf.ng : -sf.ng;
            push_ray(&st, offset_ray(sf.p, n_out, sf.offset), r_dir, w_reflect, depth + 1,
                     counters);
            ++*secondary_rays;
        }
#endif
    }
    return colour;
}

/* Pixels to work-items (PixelMapping, renderer/trace/scene_upload.h), the same image either way:
 * - REEL_PIXEL_SPANS (CPU devices): a work-item shades a span of REEL_PIXEL_SPAN pixels of a
 *   row; per stratified sample it sets up their primary rays together in float8 arithmetic
 *   (camera_ray_span: the divisions and square root of eight rays at once) and then traces
 *   them one after another.
 * - otherwise one pixel per work-item, one tile per group, and each sample is two phases
 *   split by a barrier: first every work-item of the tile sets up its primary ray into local
 *   memory, then each traces its own. PoCL runs a group's work-items one after another, so
 *   without the split every ray's setup latency sat on the critical path between two
 *   traversals (as its own loop the set-ups overlap).
 *
 * counts: one uint8 per work-item (REEL_COUNTER_*: rays by kind, overflow, and in the counting
 * variant node visits and triangle tests), summed by count_rays.cl. Per-item slots instead of
 * a local-memory reduction and global atomics. */
__kernel __attribute__((reqd_work_group_size(REEL_TRACE_WG, 1, 1))) void whitted(
    __global const Triangle* triangles, __global const WideNode* nodes,
    __global const BvhNode* binary_nodes, __global const int* tri_indices,
    __global const uint* material_ids, __global const TraceMaterial* materials,
    __global const TraceLight* lights, __global const float* normals, __global const float* uvs,
    __global const TextureInfo* textures, __global const float4* texels, TraceParams params,
    __global float4* image, __global uint8* counts) {
    int primary = 0, shadow = 0, secondary = 0;
    TraversalCounters tc = traversal_counters();
    const SceneGeometry g =
        scene_geometry(triangles, nodes, binary_nodes, tri_indices, params.triangle_count);
    SceneShading s;
    s.material_ids = material_ids;
    s.materials = materials;
    s.lights = lights;
    s.normals = normals;
    s.uvs = uvs;
    s.textures = textures;
    s.texels = texels;
    s.light_count = params.light_count;
    const float inv_spp = 1.0f / (float)(params.samples_x * params.samples_y);
#ifdef REEL_PIXEL_SPANS
    int x0, y;
    const int span = pixel_span(&params, &x0, &y);
    float3 colour[REEL_PIXEL_SPAN];
    float coverage[REEL_PIXEL_SPAN];
    for (int k = 0; k < REEL_PIXEL_SPAN; ++k) {
        colour[k] = (float3)(0.0f);
        coverage[k] = 0.0f;
    }
    for (int j = 0; j < params.samples_y && span > 0; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            Ray rays[REEL_PIXEL_SPAN];
            camera_ray_span(&params, x0, y, i, j, rays);
            for (int k = 0; k < span; ++k) {
                ++primary;
                colour[k] +=
                    trace_sample(&g, &s, &params, &rays[k], &coverage[k], &shadow, &secondary, &tc);
            }
        }
    }
    for (int k = 0; k < span; ++k)
        image[y * params.width + x0 + k] = (float4)(colour[k] * inv_spp, coverage[k] * inv_spp);
#else
    const int lid = (int)get_local_id(0);
    const int2 pixel = tile_pixel(&params);
    const int x = pixel.x, y = pixel.y;
    __local Ray primaries[REEL_TRACE_WG];
    const int inside = x < params.width && y < params.height;
    float3 colour = (float3)(0.0f);
    float coverage = 0.0f;
    for (int j = 0; j < params.samples_y; ++j) {
        for (int i = 0; i < params.samples_x; ++i) {
            primaries[lid] = camera_ray(&params, x, y, i, j);
            barrier(CLK_LOCAL_MEM_FENCE);
            if (inside) {
                const Ray r = primaries[lid];
                ++primary;
                colour += trace_sample(&g, &s, &params, &r, &coverage, &shadow, &secondary, &tc);
            }
            barrier(CLK_LOCAL_MEM_FENCE);
        }
    }
    if (inside) image[y * params.width + x] = (float4)(colour * inv_spp, coverage * inv_spp);
#endif
    counts[get_global_id(0)] =
        (uint8)((uint)primary, (uint)shadow, (uint)secondary, (uint)tc.overflow, tc.node_visits,
                tc.triangle_tests, 0u, 0u);
}
