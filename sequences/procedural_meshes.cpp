#include "sequences/procedural_meshes.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <numbers>
#include <random>

namespace reel {
namespace {

f32x4 to_f32x4(const glm::dvec3& p) {
    return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), 0.0f};
}

Triangle make_triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return {to_f32x4(a), to_f32x4(b), to_f32x4(c)};
}

glm::dvec3 to_dvec3(const f32x4& v) { return {v.x, v.y, v.z}; }

// std::mt19937's sequence is fixed by the standard; the conversion to doubles is ours, and
// every draw is its own statement so the order does not depend on argument evaluation.
class Rng {
  public:
    explicit Rng(std::uint32_t seed) : engine_(seed) {}

    double uniform() { return engine_() * (1.0 / 4294967296.0); }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    glm::dvec3 in_box(double half_extent) {
        const double x = uniform(-half_extent, half_extent);
        const double y = uniform(-half_extent, half_extent);
        const double z = uniform(-half_extent, half_extent);
        return {x, y, z};
    }

    glm::dvec3 unit_vector() {
        const double z = uniform(-1.0, 1.0);
        const double phi = uniform(0.0, 2.0 * std::numbers::pi);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }

  private:
    std::mt19937 engine_;
};

struct UvSphereShape {
    std::uint32_t segments;  // around the y axis, >= 3
    std::uint32_t rows;      // latitude bands minus one, >= 1; 2 * segments * rows triangles
};

UvSphereShape uv_sphere_shape(std::uint32_t n) {
    const auto rows = static_cast<std::uint32_t>(std::max(1LL, std::llround(std::sqrt(n / 4.0))));
    const auto segments = static_cast<std::uint32_t>(std::max(3LL, std::llround(n / (2.0 * rows))));
    return {segments, rows};
}

// Appends an outward-facing (counter-clockwise seen from outside) UV sphere: a fan at each
// pole and two triangles per quad between them. Vertices are computed in double, then rounded.
void append_uv_sphere(std::vector<Triangle>& out, const glm::dvec3& centre, double radius,
                      UvSphereShape shape) {
    const std::uint32_t bands = shape.rows + 1;
    const std::uint32_t s = shape.segments;
    auto vertex = [&](std::uint32_t band, std::uint32_t segment) {
        const double theta = std::numbers::pi * band / bands;
        const double phi = 2.0 * std::numbers::pi * (segment % s) / s;
        const glm::dvec3 unit{std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi)};
        return centre + radius * unit;
    };
    const glm::dvec3 top = centre + glm::dvec3(0.0, radius, 0.0);
    const glm::dvec3 bottom = centre - glm::dvec3(0.0, radius, 0.0);
    for (std::uint32_t i = 0; i < s; ++i)
        out.push_back(make_triangle(top, vertex(1, i + 1), vertex(1, i)));
    for (std::uint32_t j = 1; j + 1 < bands; ++j) {
        for (std::uint32_t i = 0; i < s; ++i) {
            const glm::dvec3 a = vertex(j, i), b = vertex(j, i + 1);
            const glm::dvec3 c = vertex(j + 1, i + 1), d = vertex(j + 1, i);
            out.push_back(make_triangle(a, b, d));
            out.push_back(make_triangle(b, c, d));
        }
    }
    for (std::uint32_t i = 0; i < s; ++i) {
        out.push_back(make_triangle(vertex(bands - 1, i), vertex(bands - 1, i + 1), bottom));
    }
}

std::vector<Triangle> unit_uv_sphere(std::uint32_t n, const glm::dvec3& centre, double radius) {
    std::vector<Triangle> out;
    out.reserve(uv_sphere_triangle_count(n));
    append_uv_sphere(out, centre, radius, uv_sphere_shape(n));
    return out;
}

// A random triangle of about `edge` size around `centre`.
Triangle random_triangle(Rng& rng, const glm::dvec3& centre, double edge) {
    const glm::dvec3 a = centre + edge * rng.in_box(0.5);
    const glm::dvec3 b = centre + edge * rng.in_box(0.5);
    const glm::dvec3 c = centre + edge * rng.in_box(0.5);
    return make_triangle(a, b, c);
}

}  // namespace

std::uint32_t uv_sphere_triangle_count(std::uint32_t n) {
    const UvSphereShape shape = uv_sphere_shape(n);
    return 2 * shape.segments * shape.rows;
}

std::vector<Triangle> sphere_field_mesh(const SphereFieldParams& params) {
    const std::uint32_t n = std::max<std::uint32_t>(params.n, 12);
    // About 256 triangles a sphere; rows <= n / (6 k) keeps every sphere at >= 3 segments.
    const auto k = static_cast<std::uint32_t>(std::max(1LL, std::llround(n / 256.0)));
    const std::uint32_t rows = std::clamp<std::uint32_t>(n / (6 * k), 1, 8);
    const std::uint32_t total_segments = n / (2 * rows);
    const double half_extent = 2.0 * std::cbrt(static_cast<double>(k));
    const double log_min_radius = std::log(0.2), log_max_radius = std::log(1.0);

    Rng rng(params.seed);
    std::vector<Triangle> out;
    out.reserve(static_cast<std::size_t>(2) * rows * total_segments);
    for (std::uint32_t i = 0; i < k; ++i) {
        const std::uint32_t segments = total_segments / k + (i < total_segments % k ? 1 : 0);
        const glm::dvec3 centre = rng.in_box(half_extent);
        const double radius = std::exp(rng.uniform(log_min_radius, log_max_radius));
        append_uv_sphere(out, centre, radius, {std::max<std::uint32_t>(segments, 3), rows});
    }
    return out;
}

std::vector<Triangle> wave_mesh(const WaveParams& params, double time_s) {
    const double n = std::max<std::uint32_t>(params.n, 1);
    const auto gx = static_cast<std::uint32_t>(std::max(1LL, std::llround(std::sqrt(n / 2.0))));
    const auto gz = static_cast<std::uint32_t>(std::max(1LL, std::llround(n / (2.0 * gx))));
    const double t = time_s;
    auto height = [t](double x, double z) {
        return 0.05 * std::sin(2.0 * std::numbers::pi * (1.5 * x - 0.5 * t)) +
               0.03 * std::sin(2.0 * std::numbers::pi * (2.0 * (0.6 * x + 0.8 * z) - 0.8 * t)) +
               0.02 * std::sin(2.0 * std::numbers::pi * (3.5 * z - 1.3 * t));
    };
    std::vector<glm::dvec3> grid;
    grid.reserve(static_cast<std::size_t>(gx + 1) * (gz + 1));
    for (std::uint32_t k = 0; k <= gz; ++k) {
        for (std::uint32_t i = 0; i <= gx; ++i) {
            const double x = -1.0 + 2.0 * i / gx, z = -1.0 + 2.0 * k / gz;
            grid.push_back({x, height(x, z), z});
        }
    }
    auto at = [&](std::uint32_t i, std::uint32_t k) { return grid[k * (gx + 1) + i]; };
    std::vector<Triangle> out;
    out.reserve(static_cast<std::size_t>(2) * gx * gz);
    for (std::uint32_t k = 0; k < gz; ++k) {
        for (std::uint32_t i = 0; i < gx; ++i) {
            // Counter-clockwise seen from +y.
            out.push_back(make_triangle(at(i, k), at(i, k + 1), at(i + 1, k)));
            out.push_back(make_triangle(at(i + 1, k), at(i, k + 1), at(i + 1, k + 1)));
        }
    }
    return out;
}

std::vector<Triangle> explode_mesh(const ExplodeParams& params, double time_s) {
    std::vector<Triangle> out = unit_uv_sphere(params.n, glm::dvec3(0.0), 1.0);
    const double distance = std::pow(params.scale_growth, std::max(0.0, time_s)) - 1.0;
    if (distance == 0.0) return out;
    for (Triangle& tri : out) {
        const glm::dvec3 a = to_dvec3(tri.v0), b = to_dvec3(tri.v1), c = to_dvec3(tri.v2);
        const glm::dvec3 centroid = (a + b + c) / 3.0;
        glm::dvec3 normal = glm::cross(b - a, c - a);
        if (glm::dot(normal, centroid) < 0.0) normal = -normal;
        const double length = glm::length(normal);
        const glm::dvec3 dir = length > 0.0 ? normal / length : glm::normalize(centroid);
        const glm::dvec3 offset = distance * dir;
        tri = make_triangle(a + offset, b + offset, c + offset);
    }
    return out;
}

std::vector<Triangle> one_point_mesh(std::uint32_t n) {
    const glm::dvec3 p(1.0, 2.0, 3.0);
    return std::vector<Triangle>(n, make_triangle(p, p, p));
}

std::vector<Triangle> identical_mesh(std::uint32_t n) {
    return std::vector<Triangle>(n, make_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
}

std::vector<Triangle> coplanar_mesh(std::uint32_t n, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<Triangle> out;
    out.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const double cx = rng.uniform(-10.0, 10.0), cy = rng.uniform(-10.0, 10.0);
        const double edge = rng.uniform(0.1, 1.0);
        glm::dvec3 v[3];
        for (glm::dvec3& p : v) {
            const double dx = rng.uniform(-0.5, 0.5), dy = rng.uniform(-0.5, 0.5);
            p = {cx + edge * dx, cy + edge * dy, 0.0};
        }
        out.push_back(make_triangle(v[0], v[1], v[2]));
    }
    return out;
}

std::vector<Triangle> slivers_mesh(std::uint32_t n, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<Triangle> out;
    out.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 centre = rng.in_box(50.0);
        const glm::dvec3 dir = rng.unit_vector();
        const double length = rng.uniform(5.0, 20.0);
        // Any unit vector not parallel to dir gives the (tiny) width direction.
        const glm::dvec3 helper =
            std::abs(dir.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
        const glm::dvec3 side = glm::normalize(glm::cross(dir, helper));
        out.push_back(make_triangle(centre - 0.5 * length * dir, centre + 0.5 * length * dir,
                                    centre + 1e-4 * length * side));
    }
    return out;
}

std::vector<Triangle> far_mesh(std::uint32_t n, double distance) {
    const glm::dvec3 centre = glm::dvec3(distance / std::sqrt(3.0));
    return unit_uv_sphere(n, centre, 1.0);
}

std::vector<Triangle> tiny_mesh(std::uint32_t n, double scale) {
    return unit_uv_sphere(n, glm::dvec3(0.0), scale);
}

std::vector<Triangle> mixed_scale_mesh(std::uint32_t n, std::uint32_t seed) {
    Rng rng(seed);
    std::vector<Triangle> out;
    out.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const bool big = i % 2 == 0;
        const glm::dvec3 centre = rng.in_box(big ? 1e8 : 1e-4);
        out.push_back(random_triangle(rng, centre, big ? 1e7 : 1e-7));
    }
    return out;
}

std::vector<Triangle> degenerate_mix_mesh(std::uint32_t n) {
    std::vector<Triangle> mesh = unit_uv_sphere(n - n / 4, glm::dvec3(0.0), 1.0);
    if (mesh.size() > n) mesh.resize(n);
    const std::uint64_t normal_count = mesh.size();
    const std::uint64_t degenerate_count = n - normal_count;
    std::vector<Triangle> out;
    out.reserve(n);
    std::uint64_t emitted = 0;
    for (std::uint64_t j = 0; j < normal_count; ++j) {
        const Triangle& t = mesh[j];
        out.push_back(t);
        while (emitted < (j + 1) * degenerate_count / normal_count) {
            const f32x4 a = t.v0, b = t.v1;
            switch (emitted % 3) {
                case 0:
                    out.push_back({a, a, a});
                    break;
                case 1:
                    out.push_back({a, a, b});
                    break;
                default: {
                    // Exactly collinear: only x differs, so rounding cannot add area.
                    const f32x4 end{b.x, a.y, a.z, 0.0f};
                    const f32x4 mid{0.5f * (a.x + b.x), a.y, a.z, 0.0f};
                    out.push_back({a, mid, end});
                }
            }
            ++emitted;
        }
    }
    return out;
}

}  // namespace reel
