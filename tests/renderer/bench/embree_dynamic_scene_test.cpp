// EmbreeDynamicScene (renderer/bench/embree_dynamic_scene.h), the embree-scene-low anchor: one
// dynamic LOW scene kept across frames. Its hits are checked ray by ray against a HIGH scene
// built afresh over the same triangles (renderer/bench/embree_scene.h), frame after frame.
#include "renderer/bench/embree_dynamic_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "renderer/bench/embree_cast.h"
#include "renderer/bench/embree_scene.h"
#include "renderer/trace/scene_upload.h"
#include "sequences/mesh_input.h"
#include "sequences/sequence.h"
#include "tests/support/data_path.h"

namespace reel {
namespace {

// Shared by a primID on at least this share of the rays: the trees differ, so a ray through a
// shared edge or vertex may name either triangle.
constexpr double kSamePrimShare = 0.999;

// The closest triangle of every ray (-1 on a miss).
std::vector<int> hits_of(RTCScene scene, const PrimaryRays& rays) {
    std::vector<int> prims;
    embree_cast(scene, rays, 2, nullptr, &prims);
    return prims;
}

std::vector<int> high_scene_hits(const std::vector<Triangle>& tris, const PrimaryRays& rays) {
    EmbreeScene high;
    high.build(tris, EmbreeScene::Quality::high);
    return hits_of(high.scene(), rays);
}

double same_share(const std::vector<int>& a, const std::vector<int>& b) {
    std::size_t same = 0;
    for (std::size_t r = 0; r < a.size(); ++r) same += a[r] == b.at(r);
    return static_cast<double>(same) / a.size();
}

std::size_t hit_count(const std::vector<int>& prims) {
    return prims.size() - std::count(prims.begin(), prims.end(), -1);
}

std::vector<Triangle> moved(std::vector<Triangle> tris, float dx, float dy) {
    for (Triangle& t : tris)
        for (f32x4* v : {&t.v0, &t.v1, &t.v2}) {
            v->x += dx;
            v->y += dy;
        }
    return tris;
}

class EmbreeDynamicSceneTest : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!embree_scene_available()) GTEST_SKIP() << "reel is built without Embree";
        bunny_ = load_triangles(test::data_path("obj/bunny.obj"));
        ASSERT_GT(bunny_.size(), 1000u);
        RenderSettings settings;
        settings.width = 160;
        settings.height = 90;
        settings.spp = 1;
        // One camera for every frame: the first frame's framing, so that moved triangles
        // move in the image.
        rays_ = primary_rays(
            to_trace_params(framing_camera(bunny_), settings, 0, static_cast<int>(bunny_.size())));
    }

    // The kept scene's frame over `tris`: built, and its hits as the HIGH scene's.
    std::vector<int> frame_agrees_with_high(EmbreeDynamicScene& low,
                                            const std::vector<Triangle>& tris) {
        EXPECT_GE(low.build(tris), 0.0);
        const std::vector<int> hits = hits_of(low.scene(), rays_);
        EXPECT_GE(same_share(hits, high_scene_hits(tris, rays_)), kSamePrimShare)
            << tris.size() << " triangles";
        return hits;
    }

    std::vector<Triangle> bunny_;
    PrimaryRays rays_;
};

TEST_F(EmbreeDynamicSceneTest, KeptSceneBuildsCastsAndAgreesWithTheHighScene) {
    EmbreeDynamicScene low;
    const std::vector<int> hits = frame_agrees_with_high(low, bunny_);
    // The framing camera sees the bunny on much of the image, and the background around it.
    EXPECT_GT(hit_count(hits), rays_.count() / 10);
    EXPECT_LT(hit_count(hits), rays_.count());
    // The same frame again, as the scale bench's rounds rebuild it: the same hits.
    EXPECT_EQ(frame_agrees_with_high(low, bunny_), hits);
}

TEST_F(EmbreeDynamicSceneTest, MovedVerticesGiveHitsAtTheMovedPositionsNotStaleOnes) {
    EmbreeDynamicScene low;
    const std::vector<int> first = frame_agrees_with_high(low, bunny_);
    // A quarter of the bunny's width sideways and a little up: many rays now hit other
    // triangles or miss, which a stale tree (or stale vertices) would not show.
    float lo = bunny_[0].v0.x, hi = lo;
    for (const Triangle& t : bunny_)
        for (const f32x4* v : {&t.v0, &t.v1, &t.v2})
            lo = std::min(lo, v->x), hi = std::max(hi, v->x);
    const std::vector<Triangle> shifted = moved(bunny_, 0.25f * (hi - lo), 0.05f * (hi - lo));
    const std::vector<int> second = frame_agrees_with_high(low, shifted);
    EXPECT_LT(same_share(second, first), 0.9);
}

TEST_F(EmbreeDynamicSceneTest, FramesWithOtherTriangleCountsReshareTheBuffers) {
    EmbreeDynamicScene low;
    frame_agrees_with_high(low, bunny_);
    // Fewer triangles (the buffers shrink), then more than at first (they grow, and move).
    const std::vector<Triangle> half(bunny_.begin(), bunny_.begin() + bunny_.size() / 2);
    frame_agrees_with_high(low, half);
    std::vector<Triangle> twice = bunny_;
    const std::vector<Triangle> copy = moved(bunny_, 0.0f, 0.5f);
    twice.insert(twice.end(), copy.begin(), copy.end());
    const std::vector<int> hits = frame_agrees_with_high(low, twice);
    // Some rays hit the second copy's triangles, which the first frames did not have.
    EXPECT_TRUE(std::any_of(hits.begin(), hits.end(),
                            [&](int p) { return p >= static_cast<int>(bunny_.size()); }));
}

TEST_F(EmbreeDynamicSceneTest, AnEmptyFrameHitsNothingAndTheNextFrameWorks) {
    EmbreeDynamicScene low;
    EXPECT_GE(low.build({}), 0.0);
    EXPECT_EQ(hit_count(hits_of(low.scene(), rays_)), 0u);
    frame_agrees_with_high(low, bunny_);
}

}  // namespace
}  // namespace reel
