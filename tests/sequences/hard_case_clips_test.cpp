// The hard numerical cases as clips: every case opens, renders something sensible (finite
// camera away from the bounds, lights, materials), is deterministic and keeps its triangles.

#include "sequences/hard_case_clips.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "kernels/host/error.h"
#include "sequences/builtin_meshes.h"
#include "sequences/sequence.h"

namespace reel {
namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(HardCaseClips, EveryHardMeshHasAClip) {
    const std::vector<BuiltinClipInfo> clips = hard_case_clip_infos();
    std::vector<std::string> names;
    for (const BuiltinClipInfo& c : clips) names.push_back(c.name);
    EXPECT_EQ(names, (std::vector<std::string>{"hard-one-point", "hard-identical", "hard-coplanar",
                                               "hard-slivers", "hard-far", "hard-tiny",
                                               "hard-mixed-scale", "hard-degenerate-mix"}));
    for (const BuiltinClipInfo& c : clips) {
        EXPECT_TRUE(is_builtin_clip_spec("builtin:" + c.name));
        EXPECT_EQ(c.keys.front().name, "n");
    }
    EXPECT_NE(builtin_clips_help().find("hard-far:n=10000,distance=1e+06,ground=1,duration=4"),
              std::string::npos)
        << builtin_clips_help();
}

TEST(HardCaseClips, EachCaseIsARenderableScene) {
    for (const BuiltinClipInfo& c : hard_case_clip_infos()) {
        const std::string spec = "builtin:" + c.name + ":n=300";
        const auto clip = open_sequence(spec);
        EXPECT_EQ(clip->duration_s(), 4.0);
        const std::vector<Triangle> mesh =
            builtin_triangles(parse_builtin_spec("builtin:" + c.name.substr(5) + ":n=300"), 0.0);
        for (const double t : {0.0, 1.3}) {
            const FrameScene s = clip->evaluate(t);
            ASSERT_EQ(s.triangles.size(), mesh.size() + 2) << spec;  // + the ground quad
            EXPECT_EQ(std::memcmp(s.triangles.data(), mesh.data(), mesh.size() * sizeof(Triangle)),
                      0)
                << spec;
            ASSERT_EQ(s.material_ids.size(), s.triangles.size());
            EXPECT_EQ(s.material_ids.back(), 1u);
            EXPECT_EQ(s.materials.size(), 2u);
            EXPECT_EQ(s.lights.size(), 2u);
            ASSERT_TRUE(s.camera.has_value());
            EXPECT_TRUE(finite(s.camera->position)) << spec;
            EXPECT_TRUE(finite(s.lights[1].position)) << spec;
            EXPECT_TRUE(std::isfinite(s.lights[1].intensity) && s.lights[1].intensity > 0) << spec;
            // A usable view: the camera is not at its target, even where float spacing is coarse.
            EXPECT_GT(glm::length(s.camera->look_at - s.camera->position), 0.0f) << spec;
        }
    }
}

TEST(HardCaseClips, CameraOrbitsAndClipIsDeterministic) {
    const auto clip = open_sequence("builtin:hard-far:n=500,distance=1e5");
    const FrameScene a = clip->evaluate(0.5), b = clip->evaluate(0.5), c = clip->evaluate(1.5);
    EXPECT_EQ(a.camera->position, b.camera->position);
    EXPECT_NE(a.camera->position, c.camera->position);
    EXPECT_EQ(a.camera->look_at, c.camera->look_at);
    // Back where it started after one orbit (up to rounding).
    EXPECT_LT(
        glm::length(clip->evaluate(0.0).camera->position - clip->evaluate(4.0).camera->position),
        1e-2f);
    // Far away: the camera sits near the sphere at ~1e5, not at the origin.
    EXPECT_GT(glm::length(a.camera->position), 9e4f);
    EXPECT_LT(glm::length(a.camera->position - a.camera->look_at), 100.0f);
}

TEST(HardCaseClips, KeysParseStrictlyAndGroundCanBeLeftOut) {
    EXPECT_EQ(open_sequence("builtin:hard-tiny:n=200,ground=0")->evaluate(0).triangles.size(),
              builtin_triangles(parse_builtin_spec("builtin:tiny:n=200"), 0).size());
    EXPECT_EQ(open_sequence("builtin:hard-slivers:n=50,seed=7,duration=2")->duration_s(), 2.0);
    EXPECT_THROW(open_sequence("builtin:hard-far:n=10,size=3"), Error);
    EXPECT_THROW(open_sequence("builtin:hard-far:n=10,ground=2"), Error);
    EXPECT_THROW(open_sequence("builtin:hard-tiny:scale=0"), Error);
}

TEST(HardCaseClips, DegenerateBoundsAreFramedAsAUnitBox) {
    const FrameScene s = open_sequence("builtin:hard-one-point:n=10")->evaluate(0.0);
    EXPECT_EQ(s.camera->look_at, glm::vec3(1, 2, 3));
    const float d = glm::length(s.camera->position - s.camera->look_at);
    EXPECT_GT(d, 0.5f);
    EXPECT_LT(d, 20.0f);
}

}  // namespace
}  // namespace reel
