// PixelMapping (renderer/trace/tracer.h): the Whitted kernel gives the same image and ray counts
// whether a work-item takes one pixel of a tile or a span of REEL_PIXEL_SPAN pixels whose rays
// it sets up together, bit for bit (tests/renderer/bench/primary_cast_test.cpp checks the same
// for the cast's hits); and CPU devices get spans by default.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "kernels/host/error.h"
#include "renderer/trace/scene_upload.h"
#include "sequences/sequence.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

void expect_same_render(const FrameScene& scene, const Camera& camera,
                        const RenderSettings& settings, const std::string& name) {
    Tracer tiles(test::shared_context()), spans(test::shared_context());
    tiles.set_pixel_mapping(PixelMapping::tiles);
    spans.set_pixel_mapping(PixelMapping::spans);
    TraceStats ts, ss;
    const Image a = test::render_device(scene, camera, settings, &ts, &tiles);
    const Image b = test::render_device(scene, camera, settings, &ss, &spans);
    EXPECT_NE(spans.last_defines().find("REEL_PIXEL_SPANS"), std::string::npos) << name;
    EXPECT_EQ(tiles.last_defines().find("REEL_PIXEL_SPANS"), std::string::npos) << name;
    ASSERT_EQ(a.rgba.size(), b.rgba.size()) << name;
    EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)), 0)
        << name << ": " << test::describe(test::compare_images(a, b, 0.0));
    EXPECT_EQ(ts.primary_rays, ss.primary_rays) << name;
    EXPECT_EQ(ts.shadow_rays, ss.shadow_rays) << name;
    EXPECT_EQ(ts.secondary_rays, ss.secondary_rays) << name;
}

TEST(PixelMapping, TilesAndSpansRenderTheSameImage) {
    // Widths that leave partial tiles and a partial span; 1 and 4 samples per pixel.
    for (const auto& [t, name] :
         {std::pair{test::shadows_scene(), "shadows"}, std::pair{test::mirror_scene(), "mirror"},
          std::pair{test::glass_scene(), "glass"}}) {
        RenderSettings settings = t.settings;
        settings.width = 45;
        settings.height = 19;
        settings.spp = 1;
        expect_same_render(t.scene, t.camera, settings, name);
        settings.spp = 4;
        expect_same_render(t.scene, t.camera, settings, std::string(name) + " spp 4");
    }
    // The default job's clip: every shading feature, textures, moving geometry.
    const FrameScene demo = open_sequence("builtin:demo:detail=0.5")->evaluate(0.5);
    RenderSettings settings;
    settings.width = 70;
    settings.height = 40;
    settings.max_depth = 4;
    expect_same_render(demo, *demo.camera, settings, "demo");
}

TEST(PixelMapping, PoclGetsSpans) {
    DeviceDescription pocl, rusticl, gpu;
    pocl.is_cpu = rusticl.is_cpu = true;
    pocl.platform = "Portable Computing Language";
    rusticl.platform = "rusticl";
    gpu.is_gpu = true;
    EXPECT_EQ(default_pixel_mapping(pocl), PixelMapping::spans);
    EXPECT_EQ(default_pixel_mapping(rusticl), PixelMapping::tiles);
    EXPECT_EQ(default_pixel_mapping(gpu), PixelMapping::tiles);
    EXPECT_EQ(pixel_mapping_for(pocl, nullptr), PixelMapping::spans);
    EXPECT_EQ(pixel_mapping_for(pocl, "tiles"), PixelMapping::tiles);
    EXPECT_EQ(pixel_mapping_for(gpu, "spans"), PixelMapping::spans);
    EXPECT_THROW(pixel_mapping_for(gpu, "rows"), Error);
    EXPECT_EQ(pixel_mapping_defines(PixelMapping::tiles), "");
    EXPECT_EQ(pixel_mapping_defines(PixelMapping::spans), " -D REEL_PIXEL_SPANS");
    // Work sizes: whole groups; spans cover every pixel once.
    RenderSettings settings;
    settings.width = 45;
    settings.height = 19;
    const TraceParams p = to_trace_params(Camera{}, settings, 0, 1);
    EXPECT_EQ(trace_work_items(p, PixelMapping::tiles), 6u * 3u * REEL_TRACE_WG);
    EXPECT_EQ(trace_work_items(p, PixelMapping::spans), 64u * 2u);  // 6 * 19 = 114 spans
}

}  // namespace
}  // namespace reel
