// "Model only what a scene needs": the feature set of a frame picks the trace program's -D
// switches, and attribute buffers a frame does not use are never allocated.

#include "renderer/trace/scene_upload.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <type_traits>

#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

bool has(const std::string& defines, const std::string& name) {
    return (" " + defines + " ").find(" -D " + name + " ") != std::string::npos ||
           (" " + defines).find(" -D " + name + "=") != std::string::npos;
}

TEST(SampleGrid, IsTheMostSquareFactorisation) {
    const int expect[][3] = {{1, 1, 1}, {2, 2, 1}, {3, 3, 1}, {4, 2, 2},  {6, 3, 2},
                             {7, 7, 1}, {8, 4, 2}, {9, 3, 3}, {12, 4, 3}, {16, 4, 4}};
    for (const auto& e : expect) {
        const SampleGrid g = sample_grid(e[0]);
        EXPECT_EQ(g.x, e[1]) << "spp " << e[0];
        EXPECT_EQ(g.y, e[2]) << "spp " << e[0];
    }
}

TEST(TraceDefines, FollowTheFeatures) {
    TraceFeatures f;
    EXPECT_EQ(trace_defines(f, 6), "");
    f.refraction = true;
    f.spot = true;
    const std::string d = trace_defines(f, 6);
    EXPECT_TRUE(has(d, "REEL_HAS_REFRACTION"));
    EXPECT_TRUE(has(d, "REEL_HAS_SPOT"));
    EXPECT_TRUE(has(d, "REEL_RAY_STACK"));
    EXPECT_NE(d.find("REEL_RAY_STACK=7"), std::string::npos);
    EXPECT_FALSE(has(d, "REEL_HAS_TEXTURES"));
    EXPECT_FALSE(has(d, "REEL_HAS_MIRROR"));
}

TEST(SceneFeatures, UvsWithoutTexturedMaterialsAreNoTextures) {
    test::TestScene t = test::glass_scene();  // has UVs, no texture
    ASSERT_FALSE(t.scene.uvs.empty());
    const TraceFeatures f = scene_features(t.scene);
    EXPECT_FALSE(f.textures);
    EXPECT_TRUE(f.refraction);
    EXPECT_TRUE(f.normals);
    EXPECT_TRUE(f.emission);
    EXPECT_FALSE(f.mirror);
    EXPECT_FALSE(f.spot);
}

// A plain scene compiles a program without texture, refraction, normal or mirror code and
// allocates none of their buffers; a scene with them gets both the switches and the buffers.
TEST(Tracer, CompilesOnlyTheFeaturesAFrameUses) {
    Tracer tracer(test::shared_context());
    test::TestScene plain = test::shadows_scene();
    plain.settings.width = 32;
    plain.settings.height = 24;
    plain.settings.spp = 1;
    // Renders a scene with this tracer at the plain scene's settings and returns the defines it
    // compiled with; the tracer's attribute buffers stay for the checks that follow.
    auto render = [&](const test::TestScene& t) {
        test::render_device(t.scene, t.camera, plain.settings, nullptr, &tracer);
        return tracer.last_defines();
    };
    const std::string d = render(plain);
    for (const char* off : {"REEL_HAS_TEXTURES", "REEL_HAS_REFRACTION", "REEL_HAS_NORMALS",
                            "REEL_HAS_MIRROR", "REEL_HAS_EMISSION", "REEL_RAY_STACK"})
        EXPECT_FALSE(has(d, off)) << off << " in '" << d << "'";
    for (const char* on :
         {"REEL_HAS_POINT", "REEL_HAS_SPOT", "REEL_HAS_DIRECTIONAL", "REEL_HAS_SPECULAR"})
        EXPECT_TRUE(has(d, on)) << on << " missing from '" << d << "'";
    EXPECT_EQ(tracer.attribute_bytes().normals, 0u);
    EXPECT_EQ(tracer.attribute_bytes().uvs, 0u);
    EXPECT_EQ(tracer.attribute_bytes().texels, 0u);

    const std::string glass = render(test::glass_scene());  // normals and UVs, no texture
    EXPECT_TRUE(has(glass, "REEL_HAS_REFRACTION"));
    EXPECT_TRUE(has(glass, "REEL_HAS_NORMALS"));
    EXPECT_FALSE(has(glass, "REEL_HAS_TEXTURES"));
    EXPECT_GT(tracer.attribute_bytes().normals, 0u);
    EXPECT_EQ(tracer.attribute_bytes().uvs, 0u);  // UVs exist but nothing samples them

    const std::string mirror = render(test::mirror_scene());  // textures
    EXPECT_TRUE(has(mirror, "REEL_HAS_TEXTURES"));
    EXPECT_TRUE(has(mirror, "REEL_HAS_MIRROR"));
    EXPECT_FALSE(has(mirror, "REEL_HAS_REFRACTION"));
    EXPECT_GT(tracer.attribute_bytes().uvs, 0u);
    EXPECT_GT(tracer.attribute_bytes().texels, 0u);
}

TEST(SceneUpload, LayoutsMatchTheDevice) {
    // Sizes are checked by REEL_STATIC_ASSERT on both sides (whitted.cl includes the header);
    // all fields are 4-byte scalars, so equal sizes mean equal offsets. Spot-check a few.
    static_assert(offsetof(TraceParams, width) == 12);
    static_assert(offsetof(TraceParams, background_r) == 64);
    static_assert(offsetof(TraceLight, cos_inner) == 48);
    static_assert(std::is_trivially_copyable_v<TraceParams>);
    static_assert(std::is_trivially_copyable_v<TraceMaterial>);
    const TraceParams p = to_trace_params(Camera{}, RenderSettings{}, 0, 0);
    EXPECT_EQ(p.samples_x * p.samples_y, RenderSettings{}.spp);
    EXPECT_EQ(p.tiles_x, (640 + REEL_TRACE_TILE - 1) / REEL_TRACE_TILE);
}

}  // namespace
}  // namespace reel
