#include "sequences/gltf_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sequences/gltf_node_tree.h"
#include "sequences/gltf_scene.h"
#include "tests/sequences/triangle_checks.h"
#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

GltfDocument load(const std::string& relative) {
    return GltfDocument::load(test::data_path(relative));
}

// InterpolationTest.glb animates each property once per interpolation mode, in animations
// named "Step <property>", "Linear <property>" and "CubicSpline <property>".
struct ModeAnimations {
    GltfAnimation step, linear, cubic;
};
ModeAnimations animations_by_mode(const GltfDocument& doc, const std::string& property) {
    auto prepare = [&](const std::string& mode) {
        return GltfAnimation::prepare(doc, find_gltf_animation(doc, mode + " " + property));
    };
    return {prepare("Step"), prepare("Linear"), prepare("CubicSpline")};
}

// The rotation angle about +z of a local transform whose rotation is about z.
double z_angle(const glm::dmat4& m) { return std::atan2(m[0][1], m[0][0]); }

// Angles equal modulo 2 pi.
void expect_angle(double actual, double expected, double tolerance = 1e-6) {
    const double d = std::remainder(actual - expected, 2.0 * std::numbers::pi);
    EXPECT_NEAR(d, 0.0, tolerance) << "actual " << actual << ", expected " << expected;
}

TEST(GltfAnimation, AnimatedTriangleRotatesAboutZWithShortestPathSlerp) {
    // Keyframes at 0, .25, .5, .75, 1 s: rotations of 0, 90, 180, 270 and 360 degrees about z
    // (stored as (0,0,.707,.707), (0,0,1,0), (0,0,.707,-.707), (0,0,0,1)).
    const GltfScene scene =
        GltfScene::open(test::data_path("gltf/AnimatedTriangle/AnimatedTriangle.gltf"));
    ASSERT_NE(scene.animation(), nullptr);
    EXPECT_DOUBLE_EQ(scene.duration_s(), 1.0);
    // The triangle (0,0,0) (1,0,0) (0,1,0) rotated by a about z.
    auto expect_rotated = [&](double t, double a) {
        const std::vector<Triangle> tris = scene.evaluate(t).triangles;
        ASSERT_EQ(tris.size(), 1u);
        const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
        EXPECT_NEAR(tris[0].v0.x, 0.0f, 1e-6f);
        EXPECT_NEAR(tris[0].v0.y, 0.0f, 1e-6f);
        EXPECT_NEAR(tris[0].v1.x, c, 1e-6f) << "t=" << t;
        EXPECT_NEAR(tris[0].v1.y, s, 1e-6f) << "t=" << t;
        EXPECT_NEAR(tris[0].v2.x, -s, 1e-6f) << "t=" << t;
        EXPECT_NEAR(tris[0].v2.y, c, 1e-6f) << "t=" << t;
        for (const f32x4& v : {tris[0].v0, tris[0].v1, tris[0].v2}) EXPECT_NEAR(v.z, 0.0f, 1e-6f);
    };
    expect_rotated(0.0, 0.0);
    expect_rotated(0.25, 0.5 * std::numbers::pi);
    expect_rotated(0.5, std::numbers::pi);
    expect_rotated(0.125, 0.25 * std::numbers::pi);  // slerp halfway between 0 and 90 degrees
    // Between 270 degrees (0,0,.707,-.707) and 360 (0,0,0,1) the quaternions' dot product is
    // negative: the short way passes 315 degrees, the long way would pass 135.
    expect_rotated(0.875, 1.75 * std::numbers::pi);
    // Clamped: before 0 and after 1 s the first and last keyframes (both the identity).
    expect_rotated(-3.0, 0.0);
    expect_rotated(7.0, 0.0);
}

// InterpolationTest.glb keyframe data (from its accessors 40, 41, 44, 46..51, 52..57): scale
// and rotation share their times within each group.
constexpr float kScaleTimes[] = {0.0416666679084301f, 0.4166666567325592f, 0.875f, 1.25f,
                                 1.6666666269302368f};
constexpr float kRotationTimes[] = {0.0f, 0.4166666567325592f, 0.875f, 1.25f, 1.7083333730697632f};

TEST(GltfAnimation, InterpolationTestListsNineNamedClips) {
    const GltfDocument doc = load("gltf/InterpolationTest/InterpolationTest.glb");
    const std::vector<GltfAnimationInfo> all = gltf_animations(doc);
    ASSERT_EQ(all.size(), 9u);
    EXPECT_EQ(all[0].name, "Step Scale");
    ASSERT_EQ(all[0].channels.size(), 1u);
    EXPECT_EQ(all[0].channels[0].node, 0);
    EXPECT_EQ(all[0].channels[0].path, GltfTargetPath::scale);
    EXPECT_EQ(all[0].channels[0].interpolation, GltfInterpolation::step);
    EXPECT_EQ(all[2].channels[0].interpolation, GltfInterpolation::cubic_spline);
    EXPECT_EQ(all[5].name, "Linear Rotation");
    EXPECT_EQ(all[5].channels[0].path, GltfTargetPath::rotation);
    EXPECT_DOUBLE_EQ(all[5].duration_s, kRotationTimes[4]);
    EXPECT_EQ(find_gltf_animation(doc, "Linear Rotation"), 5);
    EXPECT_EQ(find_gltf_animation(doc, "3"), 3);
}

TEST(GltfAnimation, ScaleStepLinearAndCubicSplineDifferBetweenKeyframes) {
    // Nodes 0, 3, 4 scale 1 -> .5 between keyframes 0 and 1; the cubic spline's tangents are 0.
    const GltfDocument doc = load("gltf/InterpolationTest/InterpolationTest.glb");
    const auto [step, linear, cubic] = animations_by_mode(doc, "Scale");
    auto scale_at = [&](const GltfAnimation& a, int node, double t) {
        return gltf_pose_at(doc, &a, t).local_transforms[node][0][0];
    };
    const double t0 = kScaleTimes[0], t1 = kScaleTimes[1];
    const double t = t0 + 0.25 * (t1 - t0);
    // Hermite at u = 1/4 with zero tangents: h00 = 2u^3 - 3u^2 + 1, h01 = 1 - h00.
    const double h00 = 2.0 / 64 - 3.0 / 16 + 1.0;
    EXPECT_DOUBLE_EQ(scale_at(step, 0, t), 1.0);
    EXPECT_NEAR(scale_at(linear, 3, t), 0.75 * 1.0 + 0.25 * 0.5, 1e-12);
    EXPECT_NEAR(scale_at(cubic, 4, t), h00 * 1.0 + (1.0 - h00) * 0.5, 1e-12);
    EXPECT_NE(scale_at(linear, 3, t), scale_at(cubic, 4, t));

    // At every keyframe time all three give the keyframe value exactly.
    const double values[] = {1.0, 0.5, 1.0, 0.5, 1.0};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(scale_at(step, 0, kScaleTimes[k]), values[k]) << k;
        EXPECT_EQ(scale_at(linear, 3, kScaleTimes[k]), values[k]) << k;
        EXPECT_EQ(scale_at(cubic, 4, kScaleTimes[k]), values[k]) << k;
    }
    // STEP holds keyframe k up to (not including) keyframe k + 1.
    EXPECT_EQ(scale_at(step, 0, std::nextafter(double(kScaleTimes[1]), 0.0)), 1.0);
    // Clamping before the first keyframe (t = 0 < 1/24 s) and after the last.
    EXPECT_EQ(scale_at(step, 0, 0.0), 1.0);
    EXPECT_EQ(scale_at(linear, 3, 0.0), 1.0);
    EXPECT_EQ(scale_at(cubic, 4, 100.0), 1.0);
    EXPECT_EQ(scale_at(linear, 3, -1.0), 1.0);
}

TEST(GltfAnimation, RotationStepSlerpAndCubicSplineMatchHandComputedValues) {
    const GltfDocument doc = load("gltf/InterpolationTest/InterpolationTest.glb");
    const auto [step, linear, cubic] = animations_by_mode(doc, "Rotation");
    auto angle_at = [&](const GltfAnimation& a, int node, double t) {
        return z_angle(gltf_pose_at(doc, &a, t).local_transforms[node]);
    };
    // Keyframes 0 and 1: identity and -45 degrees about z (quaternion z = -sin(22.5 deg)).
    const double t0 = kRotationTimes[0], t1 = kRotationTimes[1], dt = t1 - t0;
    const double t = 0.5 * (t0 + t1);
    EXPECT_NEAR(angle_at(step, 5, t), 0.0, 1e-12);
    expect_angle(angle_at(linear, 7, t), -0.125 * std::numbers::pi);  // slerp: half of -45 degrees
    // CUBICSPLINE at u = 1/2 from the accessor's triplets: value v0 = (0,0,0,1), out-tangent
    // b0 = (0,0,0,1); in-tangent a1 = (0,0,-.04789090,.99885267), v1 = (0,0,-.38268346,.92387956).
    const double h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125;
    const double z =
        h00 * 0.0 + h10 * dt * 0.0 + h01 * -0.3826834559440613 + h11 * dt * -0.04789090156555176;
    const double w =
        h00 * 1.0 + h10 * dt * 1.0 + h01 * 0.9238795638084412 + h11 * dt * 0.9988526701927185;
    expect_angle(angle_at(cubic, 6, t), 2.0 * std::atan2(z, w), 1e-6);
    EXPECT_GT(std::abs(angle_at(cubic, 6, t) - angle_at(linear, 7, t)), 1e-3);

    // Keyframe 2 (-90 degrees) exactly for all three; node 6 and 7 have rest rotations, which
    // the channel replaces.
    for (const auto& [a, node] :
         {std::pair{&step, 5}, std::pair{&linear, 7}, std::pair{&cubic, 6}}) {
        expect_angle(angle_at(*a, node, kRotationTimes[2]), -0.5 * std::numbers::pi, 1e-6);
        expect_angle(angle_at(*a, node, 99.0), -std::numbers::pi,
                     1e-6);  // clamped to the last (-180)
    }
}

TEST(GltfAnimation, TranslationChannelsClampAndKeepRestParts) {
    const GltfDocument doc = load("gltf/InterpolationTest/InterpolationTest.glb");
    const auto [step, linear, cubic] = animations_by_mode(doc, "Translation");
    auto y_at = [&](const GltfAnimation& a, int node, double t) {
        return gltf_pose_at(doc, &a, t).local_transforms[node][3][1];
    };
    // Linear/cubic keyframes at 0 and 5/12 s: y from 6.621015 (linear) / 6.640117 (cubic) to 10.
    const double t1 = 0.4166666567325592, u = 0.25, t = u * t1;
    const double h00 = 2 * u * u * u - 3 * u * u + 1;
    EXPECT_NEAR(y_at(linear, 10, t), (1 - u) * 6.621014595031738 + u * 10.0, 1e-6);
    EXPECT_NEAR(y_at(cubic, 9, t), h00 * 6.640117168426514 + (1 - h00) * 10.0, 1e-6);
    EXPECT_NEAR(y_at(step, 8, t), 6.665226459503174, 1e-6);
    EXPECT_NEAR(y_at(linear, 10, -5.0), 6.621014595031738, 1e-6);
    EXPECT_NEAR(y_at(linear, 10, 50.0), 6.0, 1e-6);
    EXPECT_NEAR(y_at(cubic, 9, 50.0), 6.0, 1e-6);
    // Only the chosen animation applies: under "Linear Translation" node 9 stays at rest.
    EXPECT_NEAR(y_at(linear, 9, t), 6.734194278717041, 1e-6);
    EXPECT_NEAR(gltf_pose_at(doc, &linear, t).local_transforms[10][3][0], -3.2975807189941406,
                1e-6);
}

TEST(GltfAnimation, BoxAnimatedTranslatesAndRotatesTheShortWay) {
    // Node 0 translation: y 0 -> 2.52 (0..1.25 s), holds to 2.5 s, back to 0 at 3.708 s.
    // Node 2 rotation: (0,0,0,-1) -> (1,0,0,~0) over 1.25..2.5 s, half a turn about x.
    const GltfDocument doc = load("gltf/BoxAnimated/BoxAnimated.glb");
    const GltfAnimation anim = GltfAnimation::prepare(doc, 0);
    EXPECT_NEAR(anim.duration_s(), 3.708329916000366, 1e-9);
    const GltfNodeTree tree = GltfNodeTree::build(doc);
    auto global_at = [&](double t, int node) {
        return tree.global_transforms(gltf_pose_at(doc, &anim, t).local_transforms)[node];
    };
    EXPECT_NEAR(global_at(0.0, 2)[3][1], 0.0, 1e-9);
    EXPECT_NEAR(global_at(0.625, 2)[3][1], 1.26, 1e-6);
    EXPECT_NEAR(global_at(1.25, 2)[3][1], 2.52, 1e-6);
    const double u = (3.0 - 2.5) / (3.708329916000366 - 2.5);
    EXPECT_NEAR(global_at(3.0, 2)[3][1], (1 - u) * 2.52, 1e-6);
    // Before 1.25 s the rotation clamps to its first keyframe (the identity).
    const glm::dvec4 y(0, 1, 0, 0);
    const glm::dvec4 early = gltf_pose_at(doc, &anim, 0.5).local_transforms[2] * y;
    EXPECT_NEAR(early.y, 1.0, 1e-9);
    // Halfway, +90 degrees about x (y -> +z): the short way, after flipping the second
    // quaternion whose dot product with the first is negative. The long way gives y -> -z.
    const glm::dvec4 mid = gltf_pose_at(doc, &anim, 1.875).local_transforms[2] * y;
    EXPECT_NEAR(mid.y, 0.0, 1e-6);
    EXPECT_NEAR(mid.z, 1.0, 1e-6);
    const glm::dvec4 end = gltf_pose_at(doc, &anim, 2.5).local_transforms[2] * y;
    EXPECT_NEAR(end.y, -1.0, 1e-6);
    // The whole scene moves with node 0: the top of the bounds rises by 2.52 at 1.25 s.
    const GltfScene scene = GltfScene::open(doc.path());
    const test::Bounds b0 = test::bounds_of(scene.evaluate(0.0).triangles);
    const test::Bounds b1 = test::bounds_of(scene.evaluate(1.25).triangles);
    EXPECT_EQ(scene.evaluate(1.25).triangles.size(), 254u);
    EXPECT_NEAR(b1.hi[1] - b0.hi[1], 2.52, 1e-4);
}

TEST(GltfAnimation, UnknownAnimationNamesTheFileAndListsTheAnimations) {
    const GltfDocument doc = load("gltf/InterpolationTest/InterpolationTest.glb");
    const std::string e = test::error_text([&] { find_gltf_animation(doc, "Bounce"); });
    EXPECT_EQ(e, doc.path() +
                     ": no animation 'Bounce' (animations: 0 'Step Scale', 1 'Linear Scale', "
                     "2 'CubicSpline Scale', 3 'Step Rotation', 4 'CubicSpline Rotation', "
                     "5 'Linear Rotation', 6 'Step Translation', 7 'CubicSpline Translation', "
                     "8 'Linear Translation')");
    EXPECT_EQ(test::error_text([&] {
                  find_gltf_animation(doc, "9");
              }).rfind(doc.path() + ": no animation '9' (", 0),
              0u);
    GltfSceneOptions options;
    options.animation = "Bounce";
    EXPECT_EQ(test::error_text([&] { GltfScene::open(doc.path(), options); }), e);

    const GltfDocument box = load("gltf/Box/Box.glb");
    EXPECT_EQ(test::error_text([&] { find_gltf_animation(box, "0"); }),
              box.path() + ": no animation '0': the file has none");
    const std::string unnamed = test::data_path("gltf/SimpleSkin/SimpleSkin.gltf");
    EXPECT_EQ(test::error_text([&] { find_gltf_animation(GltfDocument::load(unnamed), "walk"); }),
              unnamed + ": no animation 'walk' (animations: 0 (unnamed))");
}

// A triangle whose node 0 has one translation channel; `times`/`values` are the sampler's
// input and output, `interpolation` its mode.
std::string write_animated(const test::ScratchDir& dir, const std::string& name,
                           const std::vector<float>& times, const std::vector<float>& values,
                           const std::string& interpolation, const std::string& output_type,
                           std::size_t output_count) {
    test::BinaryBuffer bin;
    const std::size_t tri = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t in = bin.add(times);
    const std::size_t out = bin.add(values);
    return test::write_gltf(
        dir, name, bin,
        test::buffer_views({{tri, 36}, {in, 4 * times.size()}, {out, 4 * values.size()}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": )" +
            std::to_string(times.size()) +
            R"(, "type": "SCALAR"},
  {"bufferView": 2, "componentType": 5126, "count": )" +
            std::to_string(output_count) + R"(, "type": ")" + output_type + R"("}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"mesh": 0}],
"scenes": [{"nodes": [0]}],
"animations": [{"name": "slide",
  "samplers": [{"input": 1, "output": 2, "interpolation": ")" +
            interpolation + R"("}],
  "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]
)");
}

TEST(GltfAnimation, CorruptSamplersAreClearErrors) {
    test::ScratchDir dir;
    // 3 input times, 2 output values.
    const std::string short_output =
        write_animated(dir, "short", {0, 1, 2}, {0, 0, 0, 1, 1, 1}, "LINEAR", "VEC3", 2);
    EXPECT_EQ(test::error_text([&] { GltfScene::open(short_output); }),
              short_output +
                  ": animation 0 'slide': channel 0 (node 0 translation): sampler 0 has 3 input "
                  "times but 2 output values (expected 3)");
    // CUBICSPLINE needs 3 values per keyframe.
    const std::string cubic =
        write_animated(dir, "cubic", {0, 1}, {0, 0, 0, 1, 1, 1}, "CUBICSPLINE", "VEC3", 2);
    EXPECT_EQ(test::error_text([&] { GltfScene::open(cubic); }),
              cubic +
                  ": animation 0 'slide': channel 0 (node 0 translation): sampler 0 has 2 input "
                  "times but 2 output values (expected 6: in-tangent, value and out-tangent per "
                  "keyframe)");
    const std::string backwards = write_animated(dir, "backwards", {0, 2, 1},
                                                 std::vector<float>(9, 0.0f), "LINEAR", "VEC3", 3);
    EXPECT_EQ(
        test::error_text([&] { GltfScene::open(backwards); }),
        backwards + ": animation 0 'slide': channel 0: keyframe times decrease at keyframe 2");
    const std::string wrong_type =
        write_animated(dir, "type", {0, 1}, std::vector<float>(8, 0.0f), "LINEAR", "VEC4", 2);
    EXPECT_EQ(test::error_text([&] { GltfScene::open(wrong_type); }),
              wrong_type +
                  ": animation 0 'slide': channel 0 (node 0 translation): sampler output has 4 "
                  "components per element, expected 3");
    const std::string bad_mode =
        write_animated(dir, "mode", {0, 1}, std::vector<float>(6, 0.0f), "BOUNCE", "VEC3", 2);
    EXPECT_EQ(test::error_text([&] { GltfScene::open(bad_mode); }),
              bad_mode + ": animation 0 'slide': channel 0: unknown interpolation 'BOUNCE'");
    // An output accessor that claims more values than its buffer view holds.
    const std::string overrun =
        write_animated(dir, "overrun", {0, 1}, std::vector<float>(3, 0.0f), "LINEAR", "VEC3", 2);
    EXPECT_EQ(test::error_text([&] { GltfScene::open(overrun); }),
              overrun + ": accessor 2: data needs bytes 0..24 of bufferView 2, which has 12");
    // A well-formed one for contrast.
    const std::string good =
        write_animated(dir, "good", {0, 2}, {0, 0, 0, 4, 0, 0}, "LINEAR", "VEC3", 2);
    const GltfScene scene = GltfScene::open(good);
    EXPECT_DOUBLE_EQ(scene.duration_s(), 2.0);
    EXPECT_NEAR(scene.evaluate(0.5).triangles[0].v0.x, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace reel
