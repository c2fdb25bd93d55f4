/* Poses a rig (kernels/shared/rig_types.h) into the frame's triangle soup on the device, so
 * that per frame only matrices and morph weights cross from the host. Two launches, one
 * work-item per element (no loops over the grid: kernels/NOTES.md):
 *
 *   pose_vertices:      output vertex -> morphed, then skinned or placed position and normal
 *   assemble_triangles: triangle -> the builder's Triangle, 3 vertex normals, 3 UVs
 *
 * The arithmetic follows sequences/gltf_geometry.cpp (the host path, in double): morph deltas
 * at non-zero weights; skin matrix = sum of weight * joint matrix, or the node's matrix when a
 * vertex has no weight at all; normals through the cofactor matrix (the inverse transpose up
 * to a positive factor); winding reversed where the vertex's matrix mirrors; flat normals
 * where a vertex normal is missing or degenerate. REEL_RIG_NORMALS / REEL_RIG_UVS are set by
 * the host when the rig has them ("model only what a scene needs"). */

#include "../shared/primitive.h"
#include "../shared/rig_types.h"

typedef struct Affine {
    float4 r0, r1, r2;
} Affine;

REEL_INLINE Affine load_matrix(__global const RigMatrix* m) {
    Affine a;
    a.r0 = m->r0;
    a.r1 = m->r1;
    a.r2 = m->r2;
    return a;
}

REEL_INLINE float3 apply_point(const Affine* m, float3 p) {
    const float4 p1 = (float4)(p, 1.0f);
    return (float3)(dot(m->r0, p1), dot(m->r1, p1), dot(m->r2, p1));
}

/* Columns of the upper 3 x 3 (rows are stored). */
REEL_INLINE float3 column(const Affine* m, int c) {
    return c == 0 ? (float3)(m->r0.x, m->r1.x, m->r2.x)
                  : c == 1 ? (float3)(m->r0.y, m->r1.y, m->r2.y)
                           : (float3)(m->r0.z, m->r1.z, m->r2.z);
}

REEL_INLINE float determinant3(const Affine* m) {
    return dot(column(m, 0), cross(column(m, 1), column(m, 2)));
}

/* The cofactor matrix is det(m) times the inverse transpose; times sign(det) it maps normals
 * the right way round without dividing by a determinant that may be 0. Zero stays zero. */
REEL_INLINE float3 transform_normal(const Affine* m, float3 n) {
    const float3 c0 = column(m, 0), c1 = column(m, 1), c2 = column(m, 2);
    const float3 x = cross(c1, c2), y = cross(c2, c0), z = cross(c0, c1);
    const float3 r = (dot(c0, x) < 0.0f ? -1.0f : 1.0f) * (x * n.x + y * n.y + z * n.z);
    const float len = length(r);
    return len > 0.0f ? r / len : (float3)(0.0f);
}

__kernel void pose_vertices(RigParams params, __global const RigPiece* pieces,
                            __global const uint* output_piece, __global const float4* positions,
                            __global const float4* normals, __global const float4* position_deltas,
                            __global const float4* normal_deltas, __global const uint* joints,
                            __global const float* joint_weights,
                            __global const RigMatrix* matrices,
                            __global const float* morph_weights, __global float4* posed_positions,
                            __global float4* posed_normals) {
    const uint o = (uint)get_global_id(0);
    if (o >= params.output_vertices) return;
    const RigPiece pc = pieces[output_piece[o]];
    const uint local_index = o - pc.first_output;
    const uint s = pc.first_source + local_index;

    float3 p = positions[s].xyz;
#ifdef REEL_RIG_NORMALS
    float3 n = normals[s].xyz;
#endif
    for (uint t = 0; t < pc.targets; ++t) {
        const float w = morph_weights[pc.first_weight + t];
        if (w == 0.0f) continue;
        const uint d = pc.first_delta + t * pc.vertex_count + local_index;
        p += w * position_deltas[d].xyz;
#ifdef REEL_RIG_NORMALS
        n += w * normal_deltas[d].xyz;
#endif
    }

    Affine m = load_matrix(&matrices[pc.node_matrix]);
    if (pc.influences > 0) {
        Affine blended;
        blended.r0 = blended.r1 = blended.r2 = (float4)(0.0f);
        float total = 0.0f;
        for (uint k = 0; k < pc.influences; ++k) {
            const uint slot = pc.first_influence + local_index * pc.influences + k;
            const float w = joint_weights[slot];
            if (w == 0.0f) continue;
            const Affine j = load_matrix(&matrices[pc.first_joint + joints[slot]]);
            blended.r0 += w * j.r0;
            blended.r1 += w * j.r1;
            blended.r2 += w * j.r2;
            total += w;
        }
        if (total > 0.0f) m = blended;
    }
    /* w carries the winding: -1 where this vertex's transform mirrors. */
    posed_positions[o] = (float4)(apply_point(&m, p), determinant3(&m) < 0.0f ? -1.0f : 1.0f);
#ifdef REEL_RIG_NORMALS
    posed_normals[o] = (float4)(pc.has_normals ? transform_normal(&m, n) : (float3)(0.0f), 0.0f);
#endif
}

REEL_INLINE float3 face_normal(float3 a, float3 b, float3 c) {
    const float3 n = cross(b - a, c - a);
    const float len = length(n);
    return len > 0.0f ? n / len : (float3)(0.0f, 0.0f, 1.0f);
}

__kernel void assemble_triangles(RigParams params, __global const RigTriangle* rig_triangles,
                                 __global const float4* posed_positions,
                                 __global const float4* posed_normals,
                                 __global const float2* uvs, __global Triangle* triangles,
                                 __global float* vertex_normals, __global float* vertex_uvs) {
    const uint i = (uint)get_global_id(0);
    if (i >= params.triangles) return;
    const RigTriangle rt = rig_triangles[i];
    uint v[3] = {rt.v0, rt.v1, rt.v2};
    /* The first vertex's matrix decides the winding, as on the host. */
    if (posed_positions[v[0]].w < 0.0f) {
        v[1] = rt.v2;
        v[2] = rt.v1;
    }
    const float3 a = posed_positions[v[0]].xyz;
    const float3 b = posed_positions[v[1]].xyz;
    const float3 c = posed_positions[v[2]].xyz;
    Triangle t;
    t.v0 = (float4)(a, 0.0f);
    t.v1 = (float4)(b, 0.0f);
    t.v2 = (float4)(c, 0.0f);
    triangles[i] = t;
#ifdef REEL_RIG_NORMALS
    const float3 flat = face_normal(a, b, c);
    for (int k = 0; k < 3; ++k) {
        const float3 n = posed_normals[v[k]].xyz;
        const bool missing = n.x == 0.0f && n.y == 0.0f && n.z == 0.0f;
        vstore3(missing ? flat : n, 3 * i + k, vertex_normals);
    }
#endif
#ifdef REEL_RIG_UVS
    for (int k = 0; k < 3; ++k) vstore2(uvs[v[k]], 3 * i + k, vertex_uvs);
#endif
}
