#ifndef REEL_TRACE_LIGHTS_H
#define REEL_TRACE_LIGHTS_H
/* Direct lighting of the Whitted model (shading.h has the formulas): point, spot and
 * directional lights, each with a shadow ray that stops at the first blocker. */

#include "shading.h"

/* Hermite smoothstep between the outer and inner cone cosines; a hard edge when they meet. */
REEL_INLINE float spot_factor(TraceLight l, float cos_angle) {
    if (l.cos_inner <= l.cos_outer) return cos_angle > l.cos_outer ? 1.0f : 0.0f;
    const float x = clamp((cos_angle - l.cos_outer) / (l.cos_inner - l.cos_outer), 0.0f, 1.0f);
    return x * x * (3.0f - 2.0f * x);
}

#if defined(REEL_HAS_POINT) || defined(REEL_HAS_SPOT)
#define REEL_HAS_LOCAL_LIGHTS
#endif

/* Radiance reflected towards -dir from every light, shadow rays included. Only the light
 * types the frame has are compiled in. */
REEL_INLINE float3 direct_light(const SceneGeometry* g, const SceneShading* s, const Surface* sf,
                                float3 dir, float kd, int* shadow_rays,
                                TraversalCounters* counters) {
    float3 sum = (float3)(0.0f);
#if defined(REEL_HAS_DIRECTIONAL) || defined(REEL_HAS_LOCAL_LIGHTS)
    for (int i = 0; i < s->light_count; ++i) {
        const TraceLight l = s->lights[i];
        const float3 axis = (float3)(l.dir_x, l.dir_y, l.dir_z);
        const float3 pos = (float3)(l.pos_x, l.pos_y, l.pos_z);
#if defined(REEL_HAS_DIRECTIONAL) && defined(REEL_HAS_LOCAL_LIGHTS)
        const int directional = l.type == REEL_LIGHT_DIRECTIONAL;
#elif defined(REEL_HAS_DIRECTIONAL)
        const int directional = 1;
#else
        const int directional = 0;
#endif
        float3 to_light; /* unit vector towards the light */
        float scale;     /* intensity / d^2 (point, spot) or intensity (directional) */
        if (directional) {
            to_light = -axis;
            scale = l.intensity;
        } else {
            const float3 d = pos - sf->p;
            const float d2 = dot(d, d);
            scale = l.intensity / d2;
            /* A light on the surface itself (d = 0) would give inf: it lights nothing. */
            if (!(d2 > 0.0f) || !isfinite(scale)) continue;
            to_light = d * rsqrt(d2);
#ifdef REEL_HAS_SPOT
            if (l.type == REEL_LIGHT_SPOT) scale *= spot_factor(l, dot(axis, -to_light));
#endif
        }
        const float cos_l = dot(sf->ns, to_light);
        if (!(cos_l > 0.0f) || !(scale > 0.0f)) continue;
        /* Leave on the geometric side the light is on. */
        const float3 n_out = dot(sf->ng, to_light) >= 0.0f ? sf->ng : -sf->ng;
        const float3 org = offset_ray(sf->p, n_out, sf->offset);
        ++*shadow_rays;
        /* Directional: a unit direction to infinity. Point and spot: unnormalised towards the
         * light, so that t = 1 is the light itself. */
        const Ray shadow = make_ray(org, directional ? to_light : pos - org);
        if (any_hit(g, &shadow, directional ? INFINITY : 1.0f, counters)) continue;
        float3 colour = (kd * REEL_INV_PI) * sf->albedo;
#ifdef REEL_HAS_SPECULAR
        if (sf->m.specular > 0.0f) {
            const float3 h = normalize(to_light - dir);
            colour += sf->m.specular * pow(fmax(dot(sf->ns, h), 0.0f), sf->m.shininess);
        }
#endif
        sum += (scale * cos_l) * (float3)(l.color_r, l.color_g, l.color_b) * colour;
    }
#endif
    return sum;
}

#endif
