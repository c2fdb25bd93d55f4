// Scenes of instanced real meshes (renderer/bench/instanced_meshes.h): the count asked for in
// whole instances, the same scene every time, copies that are moved, turned and scaled (not
// the mesh repeated in place), and bad inputs.

#include "renderer/bench/instanced_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kernels/host/error.h"
#include "sequences/mesh_input.h"
#include "tests/support/data_path.h"

namespace reel {
namespace {

bool same(const Triangle& a, const Triangle& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

float edge(const Triangle& t) {
    const float dx = t.v1.x - t.v0.x, dy = t.v1.y - t.v0.y, dz = t.v1.z - t.v0.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

TEST(InstancedMeshes, WholeInstancesUpToTheCount) {
    const std::vector<Triangle> bunny = load_triangles(test::data_path("obj/bunny.obj"));
    const std::vector<Triangle> teapot = load_triangles(test::data_path("obj/teapot.obj"));
    const long long want = 10 * static_cast<long long>(bunny.size() + teapot.size()) + 1;
    const std::vector<Triangle> scene = instanced_mesh_scene({bunny, teapot}, want);
    // 10 pairs, then one more bunny for the last triangle.
    EXPECT_EQ(scene.size(), 10 * (bunny.size() + teapot.size()) + bunny.size());
    for (const Triangle& t : scene)
        for (const f32x4& v : {t.v0, t.v1, t.v2})
            ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

TEST(InstancedMeshes, TheSameSceneEveryTimeAndAnotherForAnotherSeed) {
    const std::vector<Triangle> bunny = load_triangles(test::data_path("obj/bunny.obj"));
    const std::vector<Triangle> a = instanced_mesh_scene({bunny}, 3 * bunny.size());
    const std::vector<Triangle> b = instanced_mesh_scene({bunny}, 3 * bunny.size());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Triangle)), 0);
    const std::vector<Triangle> c = instanced_mesh_scene({bunny}, 3 * bunny.size(), 2);
    EXPECT_FALSE(same(a[0], c[0]));
}

TEST(InstancedMeshes, CopiesAreMovedTurnedAndScaled) {
    const std::vector<Triangle> bunny = load_triangles(test::data_path("obj/bunny.obj"));
    const std::size_t n = bunny.size();
    const std::vector<Triangle> scene = instanced_mesh_scene({bunny}, 2 * n);
    ASSERT_EQ(scene.size(), 2 * n);
    EXPECT_FALSE(same(scene[0], scene[n]));
    // A rigid motion times a scale keeps edge-length ratios within one copy: the same scale
    // for every triangle of the copy, and another for the next copy.
    const float s0 = edge(scene[0]) / edge(bunny[0]), s1 = edge(scene[n]) / edge(bunny[0]);
    EXPECT_NEAR(edge(scene[n / 2]) / edge(bunny[n / 2]), s0, 1e-3f * s0);
    EXPECT_NE(s0, s1);
}

TEST(InstancedMeshes, NoMeshesOrAnEmptyOneIsAnError) {
    EXPECT_THROW(instanced_mesh_scene({}, 10), Error);
    EXPECT_THROW(instanced_mesh_scene({std::vector<Triangle>{}}, 10), Error);
}

}  // namespace
}  // namespace reel
