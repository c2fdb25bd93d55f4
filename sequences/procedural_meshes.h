#pragma once
// Procedural triangle soups: the standard BVH benchmark scene, two animated clips and the hard
// numerical cases. Every generator is deterministic: randomness comes from a std::mt19937 with a
// fixed seed, turned into floats by reel's own arithmetic (never std::*_distribution, whose
// output differs between standard libraries), so two calls give byte-identical triangles.
//
// Sizes: `n` is the requested triangle count. Generators that scatter independent triangles
// return exactly n; tessellated ones return a count close to n (documented per generator).
// Spec strings ("builtin:wave:n=5000") are parsed in builtin_meshes.h, not here.

#include <cstdint>
#include <vector>

#include "kernels/shared/primitive.h"

namespace reel {

struct SphereFieldParams {
    std::uint32_t n = 100000;  // approximate triangle count, >= 12
    std::uint32_t seed = 1;    // placement and radii
};
// Many small UV spheres (8 latitude rows, about 16 segments each, radii 0.2..1, log-uniform)
// scattered in a cube of side 4 * cbrt(sphere count) centred at the origin. The spheres share
// floor(n / 16) segments between them, so the count is n rounded down to a multiple of 16
// (less than 16 short, within 1% from n = 1600 on; 100000 exactly). Smaller n use fewer rows.
std::vector<Triangle> sphere_field_mesh(const SphereFieldParams& params);

struct WaveParams {
    std::uint32_t n = 20000;  // approximate triangle count, >= 1 (at least 2 come out)
};
// A gx x gz grid over x, z in [-1, 1] (y up), heights from three travelling sine waves of time.
// gx = round(sqrt(n / 2)), gz = round(n / (2 gx)): 2 gx gz triangles, off by at most gx
// (exact for n = 2 k^2, e.g. 20000).
std::vector<Triangle> wave_mesh(const WaveParams& params, double time_s);

struct ExplodeParams {
    std::uint32_t n = 20000;    // approximate triangle count, >= 1 (at least 6 come out)
    double scale_growth = 1e6;  // bounds grow by this factor between t = 0 s and t = 1 s
};
// A unit UV sphere whose triangles fly apart along their outward normals by
// scale_growth^t - 1 units (t clamped to >= 0), so the bounds grow by about scale_growth per
// second, exponentially. Count as uv_sphere_triangle_count(n).
std::vector<Triangle> explode_mesh(const ExplodeParams& params, double time_s);

// The UV-sphere count used for "about n triangles" spheres: m = max(1, round(sqrt(n / 4)))
// rows, s = max(3, round(n / (2 m))) segments, 2 s m triangles (off by at most m ~ sqrt(n)/2).
std::uint32_t uv_sphere_triangle_count(std::uint32_t n);

// ---- Hard numerical cases -------------------------------------------------------------------

// n triangles whose three vertices are all the point (1, 2, 3): zero extent on every axis.
std::vector<Triangle> one_point_mesh(std::uint32_t n);
// n copies of the triangle (0,0,0) (1,0,0) (0,1,0): identical centroids.
std::vector<Triangle> identical_mesh(std::uint32_t n);
// n random triangles (edges 0.1..1) in the plane z = 0, inside [-10, 10]^2: zero z extent.
std::vector<Triangle> coplanar_mesh(std::uint32_t n, std::uint32_t seed);
// n needles: length 5..20, width 1e-4 of that, random directions, centres in [-50, 50]^3.
std::vector<Triangle> slivers_mesh(std::uint32_t n, std::uint32_t seed);
// A unit UV sphere (about n triangles) centred `distance` units from the origin along
// (1, 1, 1) / sqrt(3): large coordinates, few float bits left for the shape.
std::vector<Triangle> far_mesh(std::uint32_t n, double distance);
// The unit UV sphere (about n triangles) scaled by `scale` about the origin.
std::vector<Triangle> tiny_mesh(std::uint32_t n, double scale);
// n triangles alternating between edges ~1e7 (centres in [-1e8, 1e8]^3) and edges ~1e-7
// (centres in [-1e-4, 1e-4]^3), so both stay resolvable in float.
std::vector<Triangle> mixed_scale_mesh(std::uint32_t n, std::uint32_t seed);
// Exactly n triangles: a unit UV sphere of about 3n/4 triangles with zero-area triangles
// evenly interleaved (cycling: three equal vertices, two equal vertices, three collinear).
std::vector<Triangle> degenerate_mix_mesh(std::uint32_t n);

}  // namespace reel
