// Posing glTF scenes on the device (renderer/trace/device_rig.h, kernels/rig/pose.cl) against the
// host path in double (GltfScene::evaluate): the same triangle soup, vertex normals, UVs and
// material ids at several times of every kind of animation the test assets have (rigid node
// animation, skinning, morph targets, both, textures), within float rounding.

#include "renderer/trace/device_rig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "sequences/gltf_sequence.h"
#include "tests/support/renderer_fixtures.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

std::string asset(const std::string& relative) {
    return std::string(REEL_SHARED_DATA_DIR) + "/gltf/" + relative;
}

template <typename T>
std::vector<T> read_back(ClContext& cl, const cl::Buffer& buffer, std::size_t count) {
    std::vector<T> out(count);
    if (count > 0)
        check_cl(cl.queue().enqueueReadBuffer(buffer, CL_TRUE, 0, count * sizeof(T), out.data()),
                 "clEnqueueReadBuffer(test)");
    return out;
}

glm::vec3 vec(const f32x4& v) { return {v.x, v.y, v.z}; }

// The largest |coordinate| of the soup: float rounding of a posed vertex scales with it.
float magnitude(const std::vector<Triangle>& tris) {
    float m = 1.0f;
    for (const Triangle& t : tris)
        for (const f32x4& v : {t.v0, t.v1, t.v2})
            m = std::max({m, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return m;
}

struct RigCase {
    const char* file;
    const char* what;
};

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const RigCase& c, std::ostream* os) { *os << c.file << " (" << c.what << ")"; }

class DeviceRigTest : public ::testing::TestWithParam<RigCase> {};

// Poses `gltf` on the device at the start, two inner times and the end of its animation and
// compares every array with the host path.
void expect_device_matches_host(const Sequence& gltf) {
    ClContext& cl = test::shared_context();
    ASSERT_NE(gltf.rig(), nullptr);
    DeviceRig rig(cl, *gltf.rig());
    const double d = gltf.duration_s();
    for (const double t : {0.0, 0.37 * d, 0.81 * d, d}) {
        SCOPED_TRACE("t = " + std::to_string(t));
        const FrameScene host = gltf.evaluate(t);
        RigPose pose;
        const FrameScene shading = gltf.evaluate_posed(t, pose);
        EXPECT_TRUE(shading.triangles.empty());
        EXPECT_EQ(shading.materials.size(), host.materials.size());
        EXPECT_EQ(shading.lights.size(), host.lights.size());
        ASSERT_TRUE(shading.camera.has_value());

        RigStats stats;
        const DeviceGeometry g = rig.pose(pose, &stats);
        EXPECT_EQ(stats.upload_bytes, pose.bytes());
        ASSERT_EQ(g.count, static_cast<int>(host.triangles.size()));
        EXPECT_EQ(read_back<std::uint32_t>(cl, g.material_ids, host.material_ids.size()),
                  host.material_ids);

        const auto tris = read_back<Triangle>(cl, g.triangles, host.triangles.size());
        // Float against double: a few ulp of the coordinates, more where joint matrices are
        // blended (each term rounds); 1e-5 relative is ~100 ulp, far below a visible shift.
        const float tolerance = 1e-5f * magnitude(host.triangles);
        float worst = 0.0f;
        for (std::size_t i = 0; i < tris.size(); ++i)
            for (int k = 0; k < 3; ++k)
                worst = std::max(
                    worst, glm::length(vec((&tris[i].v0)[k]) - vec((&host.triangles[i].v0)[k])));
        EXPECT_LE(worst, tolerance);

        ASSERT_EQ(g.has_normals, !host.normals.empty());
        if (g.has_normals) {
            const auto normals = read_back<glm::vec3>(cl, g.normals, host.normals.size());
            float worst_normal = 0.0f;
            for (std::size_t i = 0; i < normals.size(); ++i)
                worst_normal = std::max(worst_normal, glm::length(normals[i] - host.normals[i]));
            // Unit vectors; flat-normal fallbacks of near-degenerate triangles round most.
            EXPECT_LE(worst_normal, 1e-4f);
        }
        ASSERT_EQ(g.has_uvs, !host.uvs.empty());
        if (g.has_uvs) {
            // Copied, never computed: equal as long as the winding decisions agree.
            EXPECT_EQ(read_back<glm::vec2>(cl, g.uvs, host.uvs.size()), host.uvs);
        }
    }
}

TEST_P(DeviceRigTest, PosesLikeTheHostPath) {
    expect_device_matches_host(*open_gltf_sequence(asset(GetParam().file)));
}

INSTANTIATE_TEST_SUITE_P(
    Assets, DeviceRigTest,
    ::testing::Values(RigCase{"BoxAnimated/BoxAnimated.glb", "rigid node animation"},
                      RigCase{"InterpolationTest/InterpolationTest.glb", "STEP/LINEAR/CUBIC"},
                      RigCase{"RiggedSimple/RiggedSimple.glb", "skinning"},
                      RigCase{"CesiumMan/CesiumMan.glb", "skinning, texture"},
                      RigCase{"RiggedFigure/RiggedFigure.glb", "skinning, 19 joints"},
                      RigCase{"AnimatedMorphCube/AnimatedMorphCube.glb", "morph normals"},
                      RigCase{"MorphPrimitivesTest/MorphPrimitivesTest.glb", "morph, 2 prims"},
                      RigCase{"SimpleMorph/SimpleMorph.gltf", "morph, no normals"},
                      RigCase{"CesiumMilkTruck/CesiumMilkTruck.glb", "rigid, textures"}),
    [](const auto& info) {
        std::string name = info.param.file;
        name = name.substr(0, name.find('/'));
        return name;
    });

// A mirroring node (scale -2, 1, 1) reverses the winding, and its normals, UVs and the flat
// normals of a primitive without NORMAL follow, as on the host; the mesh drawn a second time,
// unmirrored, gets its own output vertices.
TEST(DeviceRig, MirroredInstancesAndMissingAttributes) {
    test::ScratchDir dir;
    const std::string path = test::write_mirroring_gltf(dir, true);
    expect_device_matches_host(*open_gltf_sequence(path));
}

// The point of the rig: after the first frame, a frame sends the pose, not the triangles.
TEST(DeviceRig, PerFrameUploadIsThePoseNotTheTriangles) {
    ClContext& cl = test::shared_context();
    const auto seq = open_gltf_sequence(asset("CesiumMan/CesiumMan.glb"));
    DeviceRig rig(cl, *seq->rig());
    RigPose pose;
    seq->evaluate_posed(0.5, pose);
    const std::size_t soup = seq->rig()->triangles.size() * sizeof(Triangle);
    EXPECT_GT(rig.static_bytes(), soup);  // rest vertices, influences, corners, UVs, ids
    EXPECT_LT(pose.bytes() * 20, soup) << pose.bytes() << " pose bytes vs " << soup;
}

TEST(DeviceRig, APoseOfTheWrongShapeIsAnError) {
    ClContext& cl = test::shared_context();
    const auto seq = open_gltf_sequence(asset("RiggedSimple/RiggedSimple.glb"));
    DeviceRig rig(cl, *seq->rig());
    RigPose pose;
    seq->evaluate_posed(0.0, pose);
    pose.matrices.pop_back();
    EXPECT_THROW(rig.pose(pose), Error);
}

}  // namespace
}  // namespace reel
