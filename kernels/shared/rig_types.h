#ifndef REEL_SHARED_RIG_TYPES_H
#define REEL_SHARED_RIG_TYPES_H
/* A rig: geometry whose every frame is the same vertices moved by a few numbers. A glTF scene
 * is one (sequences/gltf_rig.h): the vertices, morph deltas, joint influences and triangle
 * corners are uploaded once, and per frame only the pose crosses to the device: one affine
 * matrix per node that places a mesh, one per skin joint, and the morph weights. The kernels
 * in kernels/rig/ then write the frame's triangle soup straight into the builder's input
 * buffer (renderer/trace/device_rig.h).
 *
 * Vertex numbering: a "source" vertex is one vertex of a mesh primitive as the file stores
 * it; an "output" vertex is a source vertex placed by one mesh instance (a primitive drawn by
 * two nodes has its source vertices once and its output vertices twice). */

#include "cl_compat.h"

/* An affine transform as the three rows of a 3 x 4 matrix: p' = (dot(r0, p1), dot(r1, p1),
 * dot(r2, p1)) with p1 = (p, 1). Rows, so that a transform is three 4-wide dot products. */
typedef struct RigMatrix {
    f32x4 r0, r1, r2;
} RigMatrix;

/* One mesh primitive drawn by one node: the output vertices
 * [first_output, first_output + vertex_count) are source vertices
 * [first_source, first_source + vertex_count) morphed and then placed. */
typedef struct RigPiece {
    u32 first_source;
    u32 first_output;
    u32 vertex_count;
    /* The pose's matrix that places the piece rigidly: the node's global transform. Skinned
     * vertices without any joint weight stay with it too (glTF's rule for such vertices). */
    u32 node_matrix;
    /* Skinned pieces: the pose's matrix of joint 0 of the skin (joint j is first_joint + j),
     * and `influences` (joint, weight) pairs per source vertex from first_influence on in the
     * rig's joint and weight arrays. influences == 0: rigid. */
    u32 first_joint;
    u32 influences;
    u32 first_influence;
    /* Morph targets: target t's delta of source vertex v sits at first_delta + t *
     * vertex_count + (v - first_source) of the delta arrays, its weight at first_weight + t
     * of the pose's weights. targets == 0: no morphing. */
    u32 targets;
    u32 first_delta;
    u32 first_weight;
    /* 1 when the primitive has vertex normals (the rig's rest normals hold them). */
    u32 has_normals;
    u32 pad;
} RigPiece;

/* One triangle of the soup: three output vertices, in the file's winding. The kernel swaps the
 * last two where the vertex's transform mirrors (negative determinant), so that front faces
 * stay front, like the host path (sequences/gltf_geometry.cpp). */
typedef struct RigTriangle {
    u32 v0, v1, v2, material;
} RigTriangle;

/* The rig's per-frame launch parameters. */
typedef struct RigParams {
    u32 output_vertices;
    u32 triangles;
    u32 piece_count;
    u32 has_normals; /* write 3 vertex normals per triangle */
    u32 has_uvs;     /* write 3 UVs per triangle */
    u32 pad0, pad1, pad2;
} RigParams;

REEL_STATIC_ASSERT(sizeof(RigMatrix) == 48, rig_matrix_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(RigPiece) == 48, rig_piece_is_48_bytes);
REEL_STATIC_ASSERT(sizeof(RigTriangle) == 16, rig_triangle_is_16_bytes);
REEL_STATIC_ASSERT(sizeof(RigParams) == 32, rig_params_is_32_bytes);

#endif
