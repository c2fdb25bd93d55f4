#include "sequences/procedural_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sequences/mesh_input.h"
#include "tests/sequences/triangle_checks.h"

namespace reel {
namespace {

using test::bounds_of;
using test::double_area;

bool same_bytes(const std::vector<Triangle>& a, const std::vector<Triangle>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Triangle)) == 0);
}

bool all_finite_with_zero_w(const std::vector<Triangle>& tris) {
    for (const Triangle& t : tris) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || v.w != 0.0f) {
                return false;
            }
        }
    }
    return true;
}

class EveryBuiltin : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBuiltin, IsDeterministicFiniteAndCloseToRequestedSize) {
    for (const std::uint32_t n : {12345u, 20000u}) {
        const std::string spec = "builtin:" + GetParam() + ":n=" + std::to_string(n);
        const std::vector<Triangle> a = load_triangles(spec, 0.25);
        const std::vector<Triangle> b = load_triangles(spec, 0.25);
        EXPECT_TRUE(same_bytes(a, b)) << spec;
        EXPECT_TRUE(all_finite_with_zero_w(a)) << spec;
        EXPECT_NEAR(static_cast<double>(a.size()), n, 0.01 * n) << spec;
    }
}

INSTANTIATE_TEST_SUITE_P(Procedural, EveryBuiltin, ::testing::ValuesIn(builtin_mesh_names()),
                         [](const auto& info) {
                             std::string s = info.param;
                             for (char& c : s) {
                                 if (c == '-') c = '_';
                             }
                             return s;
                         });

TEST(SphereField, DefaultIsTheHundredThousandTriangleBenchmark) {
    const std::vector<Triangle> a = load_triangles("builtin:sphere-field");
    EXPECT_EQ(a.size(), 100000u);
    EXPECT_TRUE(same_bytes(a, load_triangles("builtin:sphere-field")));
    EXPECT_TRUE(same_bytes(a, sphere_field_mesh({})));
    EXPECT_FALSE(same_bytes(a, load_triangles("builtin:sphere-field:seed=2")));
    // Counts are n rounded down to a multiple of 16 (less than 16 short).
    for (const std::uint32_t n : {12u, 100u, 1000u, 1601u, 54321u}) {
        const std::size_t count = sphere_field_mesh({n, 1}).size();
        EXPECT_LE(count, n);
        EXPECT_GT(count + 16, n) << n;
    }
}

TEST(SphereField, SpheresAreClosedOutwardShells) {
    // One sphere: its triangles' normals point away from the centroid of the soup.
    const std::vector<Triangle> tris = sphere_field_mesh({256, 7});
    ASSERT_EQ(tris.size(), 256u);
    const test::Bounds b = bounds_of(tris);
    for (const Triangle& t : tris) {
        const double e1[3] = {t.v1.x - t.v0.x, t.v1.y - t.v0.y, t.v1.z - t.v0.z};
        const double e2[3] = {t.v2.x - t.v0.x, t.v2.y - t.v0.y, t.v2.z - t.v0.z};
        const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                             e1[0] * e2[1] - e1[1] * e2[0]};
        const double c[3] = {(t.v0.x + t.v1.x + t.v2.x) / 3 - b.centre(0),
                             (t.v0.y + t.v1.y + t.v2.y) / 3 - b.centre(1),
                             (t.v0.z + t.v1.z + t.v2.z) / 3 - b.centre(2)};
        EXPECT_GT(n[0] * c[0] + n[1] * c[1] + n[2] * c[2], 0.0);
    }
}

TEST(Wave, MovesOverTimeOnAFixedGrid) {
    const std::vector<Triangle> t0 = wave_mesh({20000}, 0.0);
    const std::vector<Triangle> t1 = wave_mesh({20000}, 0.5);
    ASSERT_EQ(t0.size(), 20000u);
    ASSERT_EQ(t1.size(), t0.size());
    EXPECT_FALSE(same_bytes(t0, t1));
    int moved = 0;
    for (std::size_t i = 0; i < t0.size(); ++i) {
        EXPECT_EQ(t0[i].v0.x, t1[i].v0.x);
        EXPECT_EQ(t0[i].v0.z, t1[i].v0.z);
        moved += t0[i].v0.y != t1[i].v0.y;
    }
    EXPECT_GT(moved, 10000);
    const test::Bounds b = bounds_of(t0);
    EXPECT_DOUBLE_EQ(b.extent(0), 2.0);
    EXPECT_LT(b.extent(1), 0.25);
}

TEST(Explode, BoundsGrowByScaleGrowthOverOneSecond) {
    for (const double growth : {1e6, 100.0}) {
        const std::vector<Triangle> t0 = explode_mesh({20000, growth}, 0.0);
        const std::vector<Triangle> t1 = explode_mesh({20000, growth}, 1.0);
        ASSERT_EQ(t0.size(), t1.size());
        const double ratio = bounds_of(t1).max_extent() / bounds_of(t0).max_extent();
        EXPECT_GT(ratio, 0.95 * growth);
        EXPECT_LT(ratio, 1.05 * growth);
        // Triangles keep their shape: only translated.
        EXPECT_NEAR(t1[100].v1.x - t1[100].v0.x, t0[100].v1.x - t0[100].v0.x, 1e-6 * growth);
    }
    // Half a second: the square root of the growth (exponential in time).
    const double half = bounds_of(explode_mesh({2000, 1e6}, 0.5)).max_extent() /
                        bounds_of(explode_mesh({2000, 1e6}, 0.0)).max_extent();
    EXPECT_GT(half, 0.9e3);
    EXPECT_LT(half, 1.1e3);
    EXPECT_TRUE(same_bytes(load_triangles("builtin:explode:n=500,scale_growth=10", 0.7),
                           explode_mesh({500, 10.0}, 0.7)));
}

TEST(HardCases, OnePointAndIdentical) {
    const std::vector<Triangle> p = one_point_mesh(1000);
    ASSERT_EQ(p.size(), 1000u);
    for (const Triangle& t : p) {
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            EXPECT_EQ(v.x, 1.0f);
            EXPECT_EQ(v.y, 2.0f);
            EXPECT_EQ(v.z, 3.0f);
        }
    }
    const std::vector<Triangle> same = identical_mesh(777);
    ASSERT_EQ(same.size(), 777u);
    for (const Triangle& t : same) EXPECT_EQ(std::memcmp(&t, &same[0], sizeof t), 0);
    EXPECT_GT(double_area(same[0]), 0.0);
}

TEST(HardCases, CoplanarSliversMixedScale) {
    for (const Triangle& t : coplanar_mesh(5000, 3)) {
        EXPECT_EQ(t.v0.z, 0.0f);
        EXPECT_EQ(t.v1.z, 0.0f);
        EXPECT_EQ(t.v2.z, 0.0f);
    }
    for (const Triangle& t : slivers_mesh(2000, 3)) {
        const double dx = t.v1.x - t.v0.x, dy = t.v1.y - t.v0.y, dz = t.v1.z - t.v0.z;
        const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double width = double_area(t) / length;
        EXPECT_GT(length, 4.9);
        EXPECT_GT(length / width, 1000.0);
    }
    double min_extent = INFINITY, max_extent = 0.0;
    for (const Triangle& t : mixed_scale_mesh(2000, 3)) {
        const double e = bounds_of({t}).max_extent();
        min_extent = std::min(min_extent, e);
        max_extent = std::max(max_extent, e);
        EXPECT_GT(e, 0.0);
    }
    EXPECT_LT(min_extent, 1e-6);
    EXPECT_GT(max_extent, 1e6);
}

TEST(HardCases, FarAndTinySpheres) {
    const test::Bounds far = bounds_of(load_triangles("builtin:far"));
    const double cx = far.centre(0), cy = far.centre(1), cz = far.centre(2);
    EXPECT_NEAR(std::sqrt(cx * cx + cy * cy + cz * cz), 1e6, 1.0);
    EXPECT_NEAR(far.max_extent(), 2.0, 0.2);
    const test::Bounds tiny = bounds_of(load_triangles("builtin:tiny"));
    EXPECT_NEAR(tiny.max_extent(), 2e-4, 1e-6);
    EXPECT_NEAR(tiny.centre(1), 0.0, 1e-9);
    EXPECT_NEAR(bounds_of(far_mesh(1000, 5e3)).centre(2), 5e3 / std::sqrt(3.0), 1e-2);
}

TEST(HardCases, DegenerateMixHasAQuarterZeroAreaTriangles) {
    for (const std::uint32_t n : {1u, 7u, 10000u}) {
        const std::vector<Triangle> tris = degenerate_mix_mesh(n);
        ASSERT_EQ(tris.size(), n);
        std::size_t zero = 0;
        for (const Triangle& t : tris) zero += double_area(t) == 0.0;
        if (n == 10000) {
            EXPECT_GT(zero, 2000u);
            EXPECT_LT(zero, 3000u);
            EXPECT_EQ(zero, n - uv_sphere_triangle_count(n - n / 4));
        }
    }
}

}  // namespace
}  // namespace reel
