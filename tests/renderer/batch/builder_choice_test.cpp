// bvh.builder: auto's choice with injected figures (no live timings): the cost model, the
// exploration order, the learning from measured frames and the re-measuring of a builder
// left unused.

#include "renderer/batch/builder_choice.h"

#include <gtest/gtest.h>

namespace reel {
namespace {

// This machine's figures at 1M triangles, 640x360, spp 4 (the sphere field: build gpu 140 ms,
// lbvh 47 ms; trace gpu 132 ms, lbvh 153 ms over about 921,600 camera and 921,600 shadow rays).
constexpr BuilderCosts kGpu{140.0, 132e6 / 1843200};
constexpr BuilderCosts kLbvh{47.0, 153e6 / 1843200};

FrameScene scene_of(std::vector<Material> materials, int lights) {
    FrameScene s;
    s.materials = std::move(materials);
    s.lights.resize(static_cast<std::size_t>(lights));
    return s;
}

RayCounts bound_of(int width, int height, int spp, const FrameScene& scene, int max_depth = 6) {
    RenderSettings r;
    r.width = width;
    r.height = height;
    r.spp = spp;
    r.max_depth = max_depth;
    return ray_bound(scene, r);
}

Material mirror() {
    Material m;
    m.mirror = 0.8f;
    return m;
}

// The frame a builder of `costs` would have measured: `layout_ms` of the build-side cost
// booked in trace_ms, as the tracer reports it, and all of the bound traced.
FrameMeasurement measured(const std::string& builder, const BuilderCosts& costs, double triangles,
                          const RayCounts& rays, double layout_ms = 0) {
    FrameMeasurement m;
    m.builder = builder;
    m.triangles = triangles;
    m.build_ms = costs.ns_per_triangle * triangles * 1e-6 - layout_ms;
    m.trace_ms = costs.ns_per_ray * rays.total() * 1e-6 + layout_ms;
    m.layout_ms = layout_ms;
    m.rays = rays;
    m.bound = rays;
    return m;
}

// A choice past its warm-up frames, which measured each builder at `costs`.
BuilderChoice trained(const BuilderCosts& gpu, const BuilderCosts& lbvh) {
    BuilderChoice c({"gpu", "lbvh"});
    const RayCounts rays = bound_of(640, 360, 4, scene_of({Material{}}, 1));
    for (int i = 0; i < 2; ++i) {
        c.record(measured("gpu", gpu, 1e6, rays));
        c.record(measured("lbvh", lbvh, 1e6, rays));
    }
    return c;
}

BuilderChoice::Settings no_warmup(int remeasure_after, int window = 5) {
    return {.window = window, .warmup_frames = 0, .remeasure_after = remeasure_after};
}

TEST(BuilderChoice, ChoosesDifferentlyForFramesWhoseCostsClearlyDiffer) {
    const BuilderChoice c = trained(kGpu, kLbvh);
    // 1M triangles, one camera ray per pixel, diffuse: the build dominates.
    EXPECT_EQ(c.choose(1e6, bound_of(640, 360, 1, scene_of({Material{}}, 1))), "lbvh");
    // 10K triangles, 1920x1080 at spp 16 with a mirror: the rays dominate.
    EXPECT_EQ(c.choose(1e4, bound_of(1920, 1080, 16, scene_of({Material{}, mirror()}, 2))), "gpu");
    // Swap the figures and the choices swap: they come from the figures, not the names.
    const BuilderChoice swapped = trained(kLbvh, kGpu);
    EXPECT_EQ(swapped.choose(1e6, bound_of(640, 360, 1, scene_of({Material{}}, 1))), "gpu");
}

TEST(BuilderChoice, PredictsBuildPlusTrace) {
    const FrameDemand d{1e6, {1e6, 5e5, 0}};
    EXPECT_DOUBLE_EQ(predicted_frame_ms({100, 10}, d), 100 + 15);
    const std::vector<CandidateCosts> both = {{"gpu", {100, 10}}, {"lbvh", {40, 50}}};
    EXPECT_EQ(cheapest_builder(both, d), "gpu");                      // 115 against 115: the first
    EXPECT_EQ(cheapest_builder(both, {1e6, {1e6, 4e5, 0}}), "lbvh");  // 114 against 110
    EXPECT_EQ(cheapest_builder(both, {1e6, {1e6, 6e5, 0}}), "gpu");   // 116 against 120
}

TEST(BuilderChoice, BuildersTakeTurnsThroughTheWarmUpFramesThenTheModelChooses) {
    BuilderChoice c({"gpu", "lbvh"});
    const RayCounts rays = bound_of(64, 36, 1, scene_of({Material{}}, 1));
    EXPECT_EQ(c.choose(1e6, rays), "gpu");
    // An empty frame built nothing and teaches nothing: gpu is still untried.
    c.record(measured("gpu", kGpu, 0, rays));
    EXPECT_EQ(c.choose(1e6, rays), "gpu");
    // gpu's first frame is its warm-up: built, not learned from, however slow it was.
    c.record(measured("gpu", {5000, 5000}, 1e6, rays));
    BuilderCosts got;
    EXPECT_FALSE(c.costs("gpu", got));
    EXPECT_EQ(c.choose(1e6, rays), "lbvh");
    c.record(measured("lbvh", {5000, 5000}, 1e6, rays));
    EXPECT_EQ(c.choose(1e6, rays), "gpu");
    c.record(measured("gpu", kGpu, 1e6, rays));
    ASSERT_TRUE(c.costs("gpu", got));
    EXPECT_NEAR(got.ns_per_triangle, kGpu.ns_per_triangle, 1e-9);
    EXPECT_EQ(c.choose(1e6, rays), "lbvh");
    EXPECT_FALSE(c.costs("lbvh", got));
    c.record(measured("lbvh", kLbvh, 1e6, rays));
    EXPECT_EQ(c.choose(1e6, rays), "lbvh");  // the model: few rays, many triangles
    // The order given is the order tried.
    EXPECT_EQ(BuilderChoice({"lbvh", "gpu"}).choose(1e6, rays), "lbvh");
    // Without warm-up frames, one frame each.
    BuilderChoice quick({"gpu", "lbvh"}, no_warmup(0));
    quick.record(measured("gpu", kGpu, 1e6, rays));
    EXPECT_EQ(quick.choose(1e6, rays), "lbvh");
    quick.record(measured("lbvh", kLbvh, 1e6, rays));
    EXPECT_TRUE(quick.costs("lbvh", got));
}

TEST(BuilderChoice, TheEstimateFollowsTheMedianOfTheLastFrames) {
    BuilderChoice c({"gpu", "lbvh"}, no_warmup(0));
    const RayCounts rays{1e6, 0, 0};
    for (int i = 0; i < 3; ++i) c.record(measured("gpu", {100, 10}, 1e5, rays));
    BuilderCosts got;
    ASSERT_TRUE(c.costs("gpu", got));
    EXPECT_NEAR(got.ns_per_triangle, 100, 1e-9);
    EXPECT_NEAR(got.ns_per_ray, 10, 1e-9);
    // The device slows down: after 3 of 5 frames at the new figures, the median is theirs.
    for (int i = 0; i < 3; ++i) c.record(measured("gpu", {300, 30}, 1e5, rays));
    ASSERT_TRUE(c.costs("gpu", got));
    EXPECT_NEAR(got.ns_per_triangle, 300, 1e-9);
    EXPECT_NEAR(got.ns_per_ray, 30, 1e-9);
    // One frame slowed by another process moves nothing.
    c.record(measured("gpu", {3000, 300}, 1e5, rays));
    ASSERT_TRUE(c.costs("gpu", got));
    EXPECT_NEAR(got.ns_per_triangle, 300, 1e-9);
    // Frames of builders that are not candidates are ignored.
    c.record(measured("sweep", {1, 1}, 1e5, rays));
    EXPECT_FALSE(c.costs("sweep", got));
}

TEST(BuilderChoice, CountsTheLayoutWithTheBuild) {
    BuilderChoice c({"gpu"}, no_warmup(0));
    FrameMeasurement m;
    m.builder = "gpu";
    m.triangles = 1e5;
    m.build_ms = 10;
    m.trace_ms = 12;
    m.layout_ms = 2;
    m.rays = m.bound = {1e6, 0, 0};
    c.record(m);
    BuilderCosts got;
    ASSERT_TRUE(c.costs("gpu", got));
    EXPECT_NEAR(got.ns_per_triangle, 120, 1e-9);  // (10 + 2) ms over 1e5 triangles
    EXPECT_NEAR(got.ns_per_ray, 10, 1e-9);        // (12 - 2) ms over 1e6 rays
}

TEST(BuilderChoice, LearnsWhatFractionOfTheRayBoundFramesUse) {
    BuilderChoice c({"gpu"});
    const RayCounts bound{1000, 2000, 6000};
    EXPECT_EQ(c.demand(10, bound).rays.total(), bound.total());  // nothing traced yet
    FrameMeasurement m = measured("gpu", kGpu, 1e4, {1000, 500, 600});
    m.bound = bound;
    c.record(m);
    const FrameDemand d = c.demand(10, {2000, 4000, 12000});
    EXPECT_EQ(d.triangles, 10);
    EXPECT_DOUBLE_EQ(d.rays.primary, 2000);
    EXPECT_DOUBLE_EQ(d.rays.shadow, 1000);
    EXPECT_DOUBLE_EQ(d.rays.secondary, 1200);
}

TEST(BuilderChoice, ABuilderUnusedForLongIsMeasuredOnceMore) {
    BuilderChoice c({"gpu", "lbvh"}, no_warmup(4));
    const RayCounts rays = bound_of(640, 360, 1, scene_of({Material{}}, 1));
    std::vector<std::string> used;
    for (int frame = 0; frame < 12; ++frame) {
        const std::string b = c.choose(1e6, rays);
        used.push_back(b);
        c.record(measured(b, b == "gpu" ? kGpu : kLbvh, 1e6, rays));
    }
    // Exploration, then lbvh, with gpu again after 4 frames without it, and so on.
    EXPECT_EQ(used, (std::vector<std::string>{"gpu", "lbvh", "lbvh", "lbvh", "lbvh", "gpu", "lbvh",
                                              "lbvh", "lbvh", "lbvh", "gpu", "lbvh"}));
    // A re-measured frame that comes out faster than the model thought changes the choice.
    BuilderChoice d({"gpu", "lbvh"}, no_warmup(2, 1));
    d.record(measured("gpu", kGpu, 1e6, rays));
    d.record(measured("lbvh", kLbvh, 1e6, rays));
    d.record(measured("lbvh", kLbvh, 1e6, rays));
    ASSERT_EQ(d.choose(1e6, rays), "gpu");
    d.record(measured("gpu", {10, 10}, 1e6, rays));
    EXPECT_EQ(d.choose(1e6, rays), "gpu");
    // remeasure_after 0: never.
    BuilderChoice never({"gpu", "lbvh"}, no_warmup(0));
    never.record(measured("gpu", kGpu, 1e6, rays));
    for (int frame = 0; frame < 40; ++frame) {
        ASSERT_EQ(never.choose(1e6, rays), "lbvh");
        never.record(measured("lbvh", kLbvh, 1e6, rays));
    }
}

}  // namespace
}  // namespace reel
