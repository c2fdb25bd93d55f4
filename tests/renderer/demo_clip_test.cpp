// The default job's clip (builtin:demo) on the device against the double-precision reference
// tracer, at several frames of its motion: the bar (mean absolute error < 1e-3,
// under 0.1% of pixels off by more than 0.02) on the scene users render first.

#include <gtest/gtest.h>

#include "renderer/trace/reference_tracer.h"
#include "renderer/trace/tracer.h"
#include "sequences/sequence.h"
#include "tests/support/renderer_fixtures.h"

namespace reel {
namespace {

class DemoClip : public ::testing::TestWithParam<double> {};

TEST_P(DemoClip, MatchesReferenceTracer) {
    const double time_s = GetParam();
    const auto clip = open_sequence("builtin:demo:detail=0.5");
    const FrameScene scene = clip->evaluate(time_s);
    ASSERT_TRUE(scene.camera.has_value()) << "the demo clip brings its own camera";
    RenderSettings settings;
    settings.width = 128;
    settings.height = 72;
    settings.spp = 2;
    const Image device = test::render_device(scene, *scene.camera, settings);
    const Image reference = render_reference(scene, *scene.camera, settings);
    ASSERT_TRUE(test::all_finite(device));
    const test::ImageDiff d = test::compare_images(device, reference);
    test::dump_image(device, "demo_" + std::to_string(time_s) + "_device");
    std::printf("[ demo t=%.3f ] device vs reference: %s\n", time_s, test::describe(d).c_str());
    EXPECT_LT(d.mean_abs, 1e-3) << test::describe(d);
    EXPECT_LT(d.fraction_over, 1e-3) << test::describe(d);
}

// Start, a quarter and most of the way round the clip's 2 s loop.
INSTANTIATE_TEST_SUITE_P(Frames, DemoClip, ::testing::Values(0.0, 0.5, 1.625));

}  // namespace
}  // namespace reel
