// open_sequence() and the builtin:demo clip: features, determinism, motion, spec parsing.

#include "sequences/sequence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "kernels/host/error.h"
#include "sequences/procedural_clips.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

bool same_triangles(const FrameScene& a, const FrameScene& b) {
    return a.triangles.size() == b.triangles.size() &&
           std::memcmp(a.triangles.data(), b.triangles.data(),
                       a.triangles.size() * sizeof(Triangle)) == 0;
}

float max_vertex_difference(const FrameScene& a, const FrameScene& b) {
    float d = 0;
    for (std::size_t i = 0; i < a.triangles.size(); ++i)
        for (const auto& [p, q] : {std::pair{a.triangles[i].v0, b.triangles[i].v0},
                                   std::pair{a.triangles[i].v1, b.triangles[i].v1},
                                   std::pair{a.triangles[i].v2, b.triangles[i].v2}})
            d = std::max({d, std::abs(p.x - q.x), std::abs(p.y - q.y), std::abs(p.z - q.z)});
    return d;
}

TEST(DemoClip, ExercisesEveryShadingFeature) {
    const FrameScene s = demo_clip_scene(DemoClipParams{}, 0.3);
    const std::size_t n = s.triangles.size();
    EXPECT_GE(n, 10000u);
    EXPECT_LE(n, 50000u);
    ASSERT_EQ(s.material_ids.size(), n);
    ASSERT_EQ(s.normals.size(), 3 * n);
    for (const std::uint32_t id : s.material_ids) ASSERT_LT(id, s.materials.size());
    auto any = [&](auto pred) { return std::any_of(s.materials.begin(), s.materials.end(), pred); };
    EXPECT_TRUE(any([](const Material& m) { return m.mirror > 0.5f; }));
    EXPECT_TRUE(any([](const Material& m) { return m.transmission == 1.0f && m.ior == 1.5f; }));
    EXPECT_TRUE(any([](const Material& m) { return m.specular > 0.0f; }));
    EXPECT_TRUE(any([](const Material& m) { return m.emission != glm::vec3(0.0f); }));
    // Every material is used (the checker needs both tile materials).
    for (std::uint32_t m = 0; m < s.materials.size(); ++m)
        EXPECT_NE(std::count(s.material_ids.begin(), s.material_ids.end(), m), 0) << m;
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_NE(s.lights[0].type, s.lights[1].type);
    EXPECT_TRUE(std::any_of(s.lights.begin(), s.lights.end(),
                            [](const Light& l) { return l.type == LightType::directional; }));
    ASSERT_TRUE(s.camera.has_value());
    for (const glm::vec3& normal : s.normals) ASSERT_NEAR(glm::length(normal), 1.0f, 1e-4f);
}

TEST(DemoClip, IsDeterministicMovesAndLoops) {
    const DemoClipParams p;
    const FrameScene a = demo_clip_scene(p, 0.25);
    EXPECT_TRUE(same_triangles(a, demo_clip_scene(p, 0.25)));
    const FrameScene b = demo_clip_scene(p, 0.5);
    ASSERT_EQ(a.triangles.size(), b.triangles.size());  // deforms, same topology
    EXPECT_GT(max_vertex_difference(a, b), 0.1f);
    EXPECT_NE(a.camera->position, b.camera->position);
    // One loop per duration: the end matches the start up to rounding.
    EXPECT_LT(max_vertex_difference(demo_clip_scene(p, 0.0), demo_clip_scene(p, p.duration)),
              1e-4f);
}

TEST(DemoClip, TrianglesFaceOutwardLikeTheirNormals) {
    // The tracer decides entering/leaving glass from the winding: it must agree with the
    // shading normals everywhere.
    const FrameScene s = demo_clip_scene(DemoClipParams{0.25, 2.0}, 0.7);
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
        const Triangle& t = s.triangles[i];
        const glm::vec3 v0(t.v0.x, t.v0.y, t.v0.z), v1(t.v1.x, t.v1.y, t.v1.z),
            v2(t.v2.x, t.v2.y, t.v2.z);
        const glm::vec3 ng = glm::cross(v1 - v0, v2 - v0);
        const glm::vec3 ns = s.normals[3 * i] + s.normals[3 * i + 1] + s.normals[3 * i + 2];
        ASSERT_GT(glm::dot(ng, ns), 0.0f) << "triangle " << i;
    }
}

TEST(DemoClip, SpecKeysAreParsedStrictly) {
    const auto coarse = open_sequence("builtin:demo:detail=0.25");
    const auto fine = open_sequence("builtin:demo");
    EXPECT_LT(coarse->evaluate(0).triangles.size() * 2, fine->evaluate(0).triangles.size());
    EXPECT_EQ(open_sequence("builtin:demo:duration=4,detail=0.1")->duration_s(), 4.0);
    EXPECT_EQ(fine->duration_s(), 2.0);
    EXPECT_NE(fine->description().find("builtin:demo"), std::string::npos);
    EXPECT_EQ(test::error_text([] { open_sequence("builtin:demo:detial=2"); }),
              "builtin:demo:detial=2: unknown key 'detial' (keys: detail, duration)");
    EXPECT_THROW(open_sequence("builtin:demo:detail=abc"), Error);
    EXPECT_THROW(open_sequence("builtin:demo:detail=1000"), Error);
    EXPECT_THROW(open_sequence("builtin:demo:detail=1,detail=2"), Error);
    EXPECT_THROW(open_sequence("builtin:no-such-thing"), Error);
    EXPECT_NE(builtin_clips_help().find("demo:detail=1,duration=2"), std::string::npos);
}

TEST(OpenSequence, WrapsAStaticMeshAsAOneMaterialScene) {
    const auto seq = open_sequence("builtin:sphere-field:n=2000");
    EXPECT_EQ(seq->duration_s(), 0.0);
    const FrameScene s = seq->evaluate(1.0);
    EXPECT_EQ(s.triangles.size(), 2000u);
    EXPECT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.material_ids, std::vector<std::uint32_t>(2000, 0));
    EXPECT_TRUE(s.normals.empty());  // flat shading: nothing to upload
    EXPECT_EQ(s.lights.size(), 1u);
    ASSERT_TRUE(s.camera.has_value());
    // The camera looks at the centre of the bounds from outside them.
    EXPECT_GT(glm::length(s.camera->position - s.camera->look_at), 5.0f);
}

TEST(OpenSequence, AnimatedBuiltinMeshesMove) {
    const auto seq = open_sequence("builtin:wave:n=2000");
    EXPECT_GT(seq->duration_s(), 0.0);
    EXPECT_FALSE(same_triangles(seq->evaluate(0.0), seq->evaluate(0.5)));
    EXPECT_EQ(seq->evaluate(0.0).camera->position, seq->evaluate(0.5).camera->position);
}

TEST(OpenSequence, OpensMeshFiles) {
    const auto seq = open_sequence(std::string(REEL_SHARED_DATA_DIR) + "/obj/teapot.obj");
    const FrameScene s = seq->evaluate(0);
    EXPECT_GT(s.triangles.size(), 100u);
    EXPECT_EQ(s.material_ids.size(), s.triangles.size());
    EXPECT_THROW(open_sequence("/nonexistent/mesh.obj"), Error);
    EXPECT_THROW(open_sequence("mesh.xyz"), Error);
}

TEST(OpenSequence, RejectsChoicesTheSceneCannotHonour) {
    EXPECT_NO_THROW(open_sequence("builtin:demo", SequenceOptions{"", 0}));
    EXPECT_EQ(test::error_text([] {
                  open_sequence("builtin:demo", SequenceOptions{"", 2});
              }),
              "builtin:demo: has no camera 2 (only its own camera, 0)");
    EXPECT_THROW(open_sequence("builtin:wave", SequenceOptions{"walk", -1}), Error);
    // A glTF scene chosen for an input that is not a glTF file: a builtin clip, an OBJ file.
    const std::string teapot = std::string(REEL_SHARED_DATA_DIR) + "/obj/teapot.obj";
    for (const std::string& spec : {std::string("builtin:wave"), teapot}) {
        SequenceOptions scene;
        scene.scene = "1";
        EXPECT_EQ(test::error_text([&] { open_sequence(spec, scene); }),
                  spec + ": has no glTF scene '1' (scenes are chosen in glTF files only)");
    }
}

TEST(FramingCamera, FramesTheBoundsAndHandlesEmptyInput) {
    const Camera empty = framing_camera({});
    EXPECT_EQ(empty.position, glm::vec3(0, 0, 5));
    const std::vector<Triangle> t = {{{10, 0, 0, 0}, {12, 0, 0, 0}, {10, 2, 0, 0}}};
    const Camera c = framing_camera(t);
    EXPECT_EQ(c.look_at, glm::vec3(11, 1, 0));
    EXPECT_GT(glm::length(c.position - c.look_at), std::sqrt(2.0f));
}

}  // namespace
}  // namespace reel
