#include "sequences/gltf_keyframes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace reel {
namespace {

TEST(GltfKeyframes, SingleKeyframeAndNonFiniteTimesHoldTheValue) {
    GltfKeyframes keys;
    keys.components = 3;
    keys.times = {1.0};
    keys.values = {1, 2, 3};
    std::vector<double> v;
    for (double t : {0.0, 1.0, 2.0, double(NAN), double(INFINITY)}) {
        sample_keyframes(keys, t, false, v);
        EXPECT_EQ(v, (std::vector<double>{1, 2, 3})) << t;
    }
}

TEST(GltfKeyframes, EqualTimesMakeAJump) {
    GltfKeyframes keys;
    keys.components = 1;
    keys.times = {0.0, 1.0, 1.0, 2.0};
    keys.values = {0, 1, 5, 6};
    std::vector<double> v;
    sample_keyframes(keys, 0.5, false, v);
    EXPECT_EQ(v[0], 0.5);
    sample_keyframes(keys, 1.0, false, v);
    EXPECT_EQ(v[0], 5.0);
    sample_keyframes(keys, 1.5, false, v);
    EXPECT_EQ(v[0], 5.5);
}

TEST(GltfKeyframes, SlerpTakesTheShortArcAcrossTheSignFlip) {
    // 170 and -170 degrees about z, stored with opposite signs of w: 20 degrees apart the short
    // way (through 180), 340 the long way (through 0).
    const double a = 170.0 * std::numbers::pi / 180.0, b = -170.0 * std::numbers::pi / 180.0;
    GltfKeyframes keys;
    keys.components = 4;
    keys.times = {0.0, 1.0};
    keys.values = {0, 0, std::sin(a / 2), std::cos(a / 2), 0, 0, std::sin(b / 2), std::cos(b / 2)};
    std::vector<double> q;
    sample_keyframes(keys, 0.5, true, q);
    const double angle = 2.0 * std::atan2(q[2], q[3]);  // rotation angle about z
    EXPECT_NEAR(std::remainder(angle - std::numbers::pi, 2.0 * std::numbers::pi), 0.0, 1e-12);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
    sample_keyframes(keys, 0.25, true, q);
    EXPECT_NEAR(std::remainder(2.0 * std::atan2(q[2], q[3]) - 175.0 * std::numbers::pi / 180.0,
                               2.0 * std::numbers::pi),
                0.0, 1e-12);
}

TEST(GltfKeyframes, CubicSplineScalesTangentsByTheInterval) {
    // One component over [1, 3]: values 0 and 0, out-tangent 1 at the first key, in-tangent 0
    // at the second. p(u) = h10(u) * dt * 1 with dt = 2; at u = 1/2, h10 = 1/8.
    GltfKeyframes keys;
    keys.interpolation = GltfInterpolation::cubic_spline;
    keys.components = 1;
    keys.times = {1.0, 3.0};
    keys.values = {9, 0, 1, 0, 0, 9};  // (in, value, out) per key; the outer tangents are unused
    std::vector<double> v;
    sample_keyframes(keys, 2.0, false, v);
    EXPECT_DOUBLE_EQ(v[0], 0.125 * 2.0);
    sample_keyframes(keys, 0.0, false, v);
    EXPECT_EQ(v[0], 0.0);  // clamped to the first value, not its tangent
    sample_keyframes(keys, 4.0, false, v);
    EXPECT_EQ(v[0], 0.0);
}

TEST(GltfKeyframes, StepHoldsUntilTheNextKeyframe) {
    GltfKeyframes keys;
    keys.interpolation = GltfInterpolation::step;
    keys.components = 1;
    keys.times = {0.0, 1.0, 2.0};
    keys.values = {10, 20, 30};
    std::vector<double> v;
    sample_keyframes(keys, std::nextafter(1.0, 0.0), false, v);
    EXPECT_EQ(v[0], 10.0);
    sample_keyframes(keys, 1.0, false, v);
    EXPECT_EQ(v[0], 20.0);
    sample_keyframes(keys, 1.999, false, v);
    EXPECT_EQ(v[0], 20.0);
}

}  // namespace
}  // namespace reel
