#include "sequences/gltf_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <thread>

#include "sequences/gltf_sequence.h"
#include "tests/sequences/triangle_checks.h"
#include "tests/support/data_path.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

bool contains(const std::vector<std::string>& warnings, const std::string& text) {
    for (const std::string& w : warnings) {
        if (w.find(text) != std::string::npos) return true;
    }
    return false;
}

TEST(GltfCamera, CamerasGltfPerspectiveCameraAndOrthographicWarning) {
    // Node 1: camera 0 (perspective, yfov 0.7, aspect 1) at (0.5, 0.5, 3); node 2: camera 1
    // (orthographic) at the same place.
    const std::string path = test::data_path("gltf/Cameras/Cameras.gltf");
    std::vector<std::string> warnings;
    const GltfScene scene = GltfScene::open(path, {}, &warnings);
    ASSERT_EQ(scene.cameras().size(), 2u);
    EXPECT_TRUE(contains(warnings, "orthographic cameras are not supported; camera 1"));
    const FrameScene f = scene.evaluate(0.0);
    ASSERT_TRUE(f.camera.has_value());
    expect_near(f.camera->position, {0.5f, 0.5f, 3.0f});
    expect_near(f.camera->look_at, {0.5f, 0.5f, 2.0f});  // down -Z
    expect_near(f.camera->up, {0.0f, 1.0f, 0.0f});
    EXPECT_NEAR(f.camera->fov_y, 0.7 * 180.0 / glm::pi<double>(), 1e-4);
    ASSERT_TRUE(f.camera->aspect.has_value());
    EXPECT_FLOAT_EQ(*f.camera->aspect, 1.0f);

    GltfSceneOptions ortho;
    ortho.camera = 1;
    EXPECT_EQ(test::error_text([&] { GltfScene::open(path, ortho); }),
              path + ": camera 1 is orthographic; reel renders perspective cameras");
    GltfSceneOptions missing;
    missing.camera = 5;
    EXPECT_EQ(test::error_text([&] { GltfScene::open(path, missing); }),
              path + ": camera 5 does not exist (2 cameras)");
}

TEST(GltfCamera, DuckCameraUnderAScaledParent) {
    // Node 0 scales by 0.01; its child node 1 holds the camera with a rotation matrix and the
    // translation (400.113, 463.264, -431.078). The camera looks down the matrix's -Z column.
    const FrameScene f = GltfScene::open(test::data_path("gltf/Duck/Duck.glb")).evaluate(0.0);
    ASSERT_TRUE(f.camera.has_value());
    expect_near(f.camera->position, {4.00113f, 4.63264f, -4.31078f}, 1e-4f);
    const glm::vec3 forward(-0.5364750623703003f, -0.6211478114128113f, 0.571287989616394f);
    expect_near(glm::normalize(f.camera->look_at - f.camera->position), forward, 1e-5f);
    expect_near(
        f.camera->up,
        glm::normalize(glm::vec3(-0.42520490288734436f, 0.7836934328079224f, 0.4527972936630249f)),
        1e-5f);
    EXPECT_NEAR(f.camera->fov_y, 0.6605925559997559 * 180.0 / glm::pi<double>(), 1e-4);
    EXPECT_FLOAT_EQ(f.camera->aspect.value_or(0.0f), 1.5f);
}

TEST(GltfLights, LightsPunctualLampHasFivePointLightsAtTheirNodes) {
    const FrameScene f =
        GltfScene::open(test::data_path("gltf/LightsPunctualLamp/LightsPunctualLamp.gltf"))
            .evaluate(0.0);
    ASSERT_EQ(f.lights.size(), 5u);
    const glm::vec3 positions[] = {
        {0.04622355476021767f, 0.9077973365783693f, 0.006696629337966442f},
        {0.1754562258720398f, -0.7642198801040649f, -0.005704082548618317f},
        {0.13761821389198303f, 2.066983699798584f, -1.178986430168152f},
        {0.0442890003323555f, 0.25436437129974365f, -1.209032416343689f},
        {0.2920210361480713f, 1.0323998928070068f, 1.5589159727096558f}};
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(f.lights[i].type, LightType::point);
        expect_near(f.lights[i].position, positions[i], 1e-6f);
    }
    expect_near(f.lights[0].color, {1.0f, 0.6318749785423279f, 0.23909975588321689f}, 1e-6f);
    EXPECT_FLOAT_EQ(f.lights[0].intensity, 15.0f);
    EXPECT_FLOAT_EQ(f.lights[1].intensity, 1.5f);
    expect_near(f.lights[1].color, {1.0f, 1.0f, 1.0f});              // colour defaults to white
    expect_near(f.lights[0].direction, {0.0f, -1.0f, 0.0f}, 1e-6f);  // the node's -Z
}

// A triangle, a camera whose parent is lifted by 1 and whose node slides along x, a spot light
// pointing down and a directional light.
std::string write_rig(const test::ScratchDir& dir, const std::string& extra_json = {}) {
    test::BinaryBuffer bin;
    const std::size_t tri = bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::size_t times = bin.add(std::vector<float>{0, 2});
    const std::size_t slide = bin.add(std::vector<float>{0, 0, 10, 4, 0, 10});
    return test::write_gltf(dir, "rig", bin,
                            test::buffer_views({{tri, 36}, {times, 8}, {slide, 24}}) + R"(,
"accessors": [
  {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
  {"bufferView": 1, "componentType": 5126, "count": 2, "type": "SCALAR"},
  {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"cameras": [{"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}}],
"extensionsUsed": ["KHR_lights_punctual", "KHR_materials_sheen", "EXT_fancy")" +
                                extra_json + R"(],
"extensions": {"KHR_lights_punctual": {"lights": [
  {"type": "spot", "color": [1, 0.5, 0.25], "intensity": 20,
   "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}},
  {"type": "directional", "intensity": 3}]}},
"nodes": [{"mesh": 0}, {"translation": [0, 1, 0], "children": [2]}, {"camera": 0},
          {"translation": [0, 3, 0], "rotation": [-0.7071067811865476, 0, 0, 0.7071067811865476],
           "extensions": {"KHR_lights_punctual": {"light": 0}}},
          {"extensions": {"KHR_lights_punctual": {"light": 1}}}],
"scenes": [{"nodes": [0, 1, 3, 4]}],
"animations": [{"samplers": [{"input": 1, "output": 2}],
                "channels": [{"sampler": 0, "target": {"node": 2, "path": "translation"}}]}]
)");
}

TEST(GltfCamera, AnimatedCameraNodeAndSpotAndDirectionalLights) {
    test::ScratchDir dir;
    std::vector<std::string> warnings;
    const GltfScene scene = GltfScene::open(write_rig(dir), {}, &warnings);
    const FrameScene f = scene.evaluate(1.0);
    ASSERT_TRUE(f.camera.has_value());
    expect_near(f.camera->position, {2.0f, 1.0f, 10.0f});
    expect_near(f.camera->look_at, {2.0f, 1.0f, 9.0f});
    EXPECT_FALSE(f.camera->aspect.has_value());                              // from the image
    expect_near(scene.evaluate(5.0).camera->position, {4.0f, 1.0f, 10.0f});  // clamped
    ASSERT_EQ(f.lights.size(), 2u);
    EXPECT_EQ(f.lights[0].type, LightType::spot);
    expect_near(f.lights[0].position, {0.0f, 3.0f, 0.0f});
    expect_near(f.lights[0].direction, {0.0f, -1.0f, 0.0f});  // -Z turned -90 degrees about x
    expect_near(f.lights[0].color, {1.0f, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(f.lights[0].intensity, 20.0f);
    EXPECT_FLOAT_EQ(f.lights[0].inner_cone, 0.2f);
    EXPECT_FLOAT_EQ(f.lights[0].outer_cone, 0.6f);
    EXPECT_EQ(f.lights[1].type, LightType::directional);
    expect_near(f.lights[1].direction, {0.0f, 0.0f, -1.0f});
    // One warning names every ignored extension.
    int named = 0;
    for (const std::string& w : warnings) {
        if (w.find("ignoring unsupported glTF extensions") != std::string::npos) {
            ++named;
            EXPECT_EQ(w, scene.path() +
                             ": ignoring unsupported glTF extensions: KHR_materials_sheen, "
                             "EXT_fancy");
        }
    }
    EXPECT_EQ(named, 1);
}

TEST(GltfMaterials, FactorsExtensionsAndTextures) {
    const FrameScene box = GltfScene::open(test::data_path("gltf/Box/Box.glb")).evaluate(0.0);
    ASSERT_EQ(box.materials.size(), 2u);  // "Red" and the glTF default
    EXPECT_EQ(box.materials[0].name, "Red");
    expect_near(box.materials[0].base_color, {0.8f, 0.0f, 0.0f});
    EXPECT_EQ(box.materials[0].mirror, 0.0f);
    EXPECT_EQ(box.materials[0].transmission, 0.0f);
    EXPECT_EQ(box.materials[0].base_color_texture, -1);
    EXPECT_TRUE(box.textures.empty());

    std::vector<std::string> warnings;
    const GltfScene glass = GltfScene::open(
        test::data_path("gltf/TransmissionRoughnessTest/TransmissionRoughnessTest.glb"), {},
        &warnings);
    const Material& ior133 = glass.materials().at(2);
    EXPECT_EQ(ior133.name, "Mat_IOR_1.33");
    EXPECT_FLOAT_EQ(ior133.ior, 1.33f);
    EXPECT_FLOAT_EQ(ior133.transmission, 1.0f);
    expect_near(ior133.base_color, {0.5f, 0.7f, 0.9f});
    EXPECT_FLOAT_EQ(glass.materials().at(3).ior, 1.5f);  // Mat_IOR_1.50 has no KHR_materials_ior
    EXPECT_TRUE(contains(warnings, "ignoring unsupported glTF extensions: KHR_materials_volume"));

    const GltfScene duck = GltfScene::open(test::data_path("gltf/Duck/Duck.glb"));
    const FrameScene f = duck.evaluate(0.0);
    ASSERT_EQ(f.textures.size(), 1u);
    EXPECT_EQ(f.materials[0].base_color_texture, 0);
    EXPECT_EQ(f.textures[0]->width, 512);
    EXPECT_EQ(f.textures[0]->height, 512);
    ASSERT_EQ(f.textures[0]->rgba.size(), 512u * 512u * 4u);
    EXPECT_TRUE(f.textures[0]->repeat_s && f.textures[0]->repeat_t);
    double mean_r = 0.0;
    for (std::size_t i = 0; i < f.textures[0]->rgba.size(); i += 4) {
        ASSERT_TRUE(f.textures[0]->rgba[i] >= 0.0f && f.textures[0]->rgba[i] <= 1.0f);
        EXPECT_EQ(f.textures[0]->rgba[i + 3], 1.0f);
        mean_r += f.textures[0]->rgba[i];
    }
    EXPECT_GT(mean_r / (512 * 512), 0.2);  // a yellow duck

    // The lamp's emissive factor (1, 1, 1) is scaled by its emissive texture's mean colour.
    const GltfScene lamp =
        GltfScene::open(test::data_path("gltf/LightsPunctualLamp/LightsPunctualLamp.gltf"));
    const glm::vec3 e = lamp.materials().at(0).emission;
    EXPECT_TRUE(e.x > 0.0f && e.x < 1.0f) << e.x;
    EXPECT_EQ(lamp.materials().at(1).emission, glm::vec3(0.0f));
    EXPECT_GT(lamp.materials().at(2).transmission, 0.0f);
}

TEST(GltfMaterials, UnsupportedRequiredExtensionIsAnError) {
    test::ScratchDir dir;
    const std::string path = write_rig(
        dir,
        R"(, "KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression")");
    EXPECT_EQ(test::error_text([&] { GltfScene::open(path); }),
              path +
                  ": requires glTF extensions that reel does not support: "
                  "KHR_draco_mesh_compression");
}

// A glTF whose baseColor texture is a PNG data URI of a signature and then garbage.
std::string write_corrupt_texture_gltf(const test::ScratchDir& dir) {
    return test::write_textured_gltf(dir, "corrupt",
                                     std::string(R"({"uri": ")") + test::kCorruptPngUri + "\"}");
}

TEST(GltfMaterials, AnUndecodableTextureIsAnErrorNamingTheFileAndImage) {
    test::ScratchDir dir;
    const std::string path = write_corrupt_texture_gltf(dir);
    const std::string e = test::error_text([&] { GltfScene::open(path); });
    // stb_image's reason sits in the parentheses; the rest is reel's.
    const std::string head = path + ": image 0 (data URI, image/png, 31 bytes) cannot be decoded (";
    EXPECT_EQ(e.rfind(head, 0), 0u) << e;
    const std::string tail =
        "); material 0 baseColorTexture uses it (a job with textures: skip-broken draws without "
        "it)";
    EXPECT_TRUE(e.size() > head.size() + tail.size() &&
                e.compare(e.size() - tail.size(), tail.size(), tail) == 0)
        << e;
    EXPECT_EQ(e.find("base64"), std::string::npos) << e;  // never the URI's text
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;

    // open_sequence (what a job opens) errs the same by default.
    EXPECT_EQ(test::error_text([&] { open_sequence(path); }), e);

    // An image in a bufferView is named by its view, an external one by its URI.
    const std::string png(
        "\x89PNG\r\n\x1a\n"
        "this is not a PNG chunk",
        31);
    const std::string in_view = test::write_textured_gltf(
        dir, "in_view", R"({"bufferView": 2, "mimeType": "image/png"})", png);
    EXPECT_EQ(
        test::error_text([&] {
            GltfScene::open(in_view);
        }).rfind(in_view + ": image 0 (bufferView 2, image/png, 31 bytes) cannot be decoded (", 0),
        0u);
    const std::string missing =
        test::write_textured_gltf(dir, "missing", R"({"uri": "no_such.png"})");
    EXPECT_EQ(test::error_text([&] { GltfScene::open(missing); }),
              missing +
                  ": image 0 (no_such.png) cannot be read (a missing or empty file); material 0 "
                  "baseColorTexture uses it (a job with textures: skip-broken draws without it)");
}

TEST(GltfMaterials, SkipBrokenDrawsWithoutTheTextureAndWarnsOncePerImage) {
    test::ScratchDir dir;
    const std::string path = write_corrupt_texture_gltf(dir);
    SequenceOptions options;
    options.broken_textures = BrokenTextures::skip;
    std::vector<std::string> warnings;
    const std::unique_ptr<Sequence> seq = open_sequence(path, options, &warnings);
    // Two materials, two textures, one image: one warning, which names the first user.
    int about_the_image = 0;
    for (const std::string& w : warnings) about_the_image += w.find("image 0") != std::string::npos;
    EXPECT_EQ(about_the_image, 1) << testing::PrintToString(warnings);
    EXPECT_TRUE(
        contains(warnings, path + ": image 0 (data URI, image/png, 31 bytes) cannot be decoded ("));
    EXPECT_TRUE(
        contains(warnings, "; drawn without it (first used by material 0 baseColorTexture)"));

    const FrameScene f = seq->evaluate(0.0);
    EXPECT_EQ(f.triangles.size(), 2u);
    EXPECT_TRUE(f.textures.empty());
    ASSERT_GE(f.materials.size(), 2u);
    EXPECT_EQ(f.materials[0].base_color_texture, -1);
    EXPECT_EQ(f.materials[1].base_color_texture, -1);
}

TEST(GltfSequence, BoxAnimatedAsASequence) {
    const std::unique_ptr<Sequence> seq =
        open_gltf_sequence(test::data_path("gltf/BoxAnimated/BoxAnimated.glb"));
    EXPECT_NEAR(seq->duration_s(), 3.708329916000366, 1e-9);
    EXPECT_EQ(seq->description(), "BoxAnimated.glb (glTF, animation 0, 3.71 s, 254 triangles)");
    const FrameScene f = seq->evaluate(1.0);
    EXPECT_EQ(f.triangles.size(), 254u);
    EXPECT_EQ(f.material_ids.size(), 254u);
    ASSERT_EQ(f.lights.size(), 1u);  // the file has none: default_light()
    EXPECT_EQ(f.lights[0].type, LightType::directional);
    ASSERT_TRUE(f.camera.has_value());  // nor a camera: a framing camera
    EXPECT_EQ(seq->evaluate(2.0).camera->position, f.camera->position);  // fixed, not following

    GltfSceneOptions choose;
    choose.animation = "CubicSpline Rotation";
    const std::unique_ptr<Sequence> interp =
        open_gltf_sequence(test::data_path("gltf/InterpolationTest/InterpolationTest.glb"), choose);
    EXPECT_EQ(interp->description(),
              "InterpolationTest.glb (glTF, animation 4 'CubicSpline Rotation', 1.71 s, 110 "
              "triangles)");
    EXPECT_EQ(open_gltf_sequence(test::data_path("gltf/Box/Box.glb"))->duration_s(), 0.0);
}

// The rig is built on the first rig() call, once: every caller, from any thread, gets the
// same object, and it describes the whole scene.
TEST(GltfSequence, RigIsBuiltOnceOnDemand) {
    const std::unique_ptr<Sequence> seq =
        open_gltf_sequence(test::data_path("gltf/BoxAnimated/BoxAnimated.glb"));
    const Rig* from_thread = nullptr;
    std::thread other([&] { from_thread = seq->rig(); });
    const Rig* here = seq->rig();
    other.join();
    ASSERT_NE(here, nullptr);
    EXPECT_EQ(from_thread, here);
    EXPECT_EQ(seq->rig(), here);
    EXPECT_EQ(here->triangles.size(), 254u);
    EXPECT_EQ(here->material_ids.size(), 254u);
}

// The triangle count and the z of every vertex (each scene is flat), or -1 when they differ.
std::pair<std::size_t, float> count_and_z(const FrameScene& f) {
    float z = f.triangles.empty() ? -1.0f : f.triangles[0].v0.z;
    for (const Triangle& t : f.triangles)
        for (const f32x4& v : {t.v0, t.v1, t.v2})
            if (v.z != z) z = -1.0f;
    return {f.triangles.size(), z};
}

TEST(GltfScene, ChosenSceneByIndexOrNameElseTheDefault) {
    test::ScratchDir dir;
    const std::string path = test::write_two_scene_gltf(dir, "scenes", 0);
    const std::pair<std::size_t, float> day{1u, 0.0f}, night{2u, 5.0f};
    EXPECT_EQ(count_and_z(GltfScene::open(path).evaluate(0.0)), day);
    for (const char* selector : {"1", "Night"}) {
        GltfSceneOptions options;
        options.scene = selector;
        const GltfScene scene = GltfScene::open(path, options);
        EXPECT_EQ(count_and_z(scene.evaluate(0.0)), night) << selector;
        EXPECT_EQ(scene.triangle_count(), 2u) << selector;
        EXPECT_EQ(scene.geometry().tree().scene(), 1) << selector;
    }

    // The default need not be scene 0: "0" then picks scene 0, not the default.
    const std::string night_first = test::write_two_scene_gltf(dir, "night_first", 1);
    EXPECT_EQ(count_and_z(GltfScene::open(night_first).evaluate(0.0)), night);
    GltfSceneOptions zero;
    zero.scene = "0";
    EXPECT_EQ(count_and_z(GltfScene::open(night_first, zero).evaluate(0.0)), day);
    zero.scene = "Day";
    EXPECT_EQ(count_and_z(GltfScene::open(night_first, zero).evaluate(0.0)), day);
}

TEST(GltfScene, OpenSequencePassesTheSceneAndTheDescriptionNamesIt) {
    test::ScratchDir dir;
    const std::string path = test::write_two_scene_gltf(dir, "scenes", 0);
    SequenceOptions options;
    options.scene = "Night";
    const std::unique_ptr<Sequence> seq = open_sequence(path, options);
    EXPECT_EQ(seq->evaluate(0.0).triangles.size(), 2u);
    EXPECT_EQ(seq->description(), "scenes.gltf (glTF, scene 1 'Night', static, 2 triangles)");
    EXPECT_EQ(open_sequence(path)->description(),
              "scenes.gltf (glTF, scene 0 'Day', static, 1 triangles)");
    // A file with one scene has no choice to report.
    EXPECT_EQ(open_gltf_sequence(test::data_path("gltf/Box/Box.glb"))->description(),
              "Box.glb (glTF, static, 12 triangles)");
}

TEST(GltfScene, UnknownSceneNamesTheFileAndListsTheScenes) {
    test::ScratchDir dir;
    const std::string path = test::write_two_scene_gltf(dir, "scenes", 0);
    const GltfDocument doc = GltfDocument::load(path);
    EXPECT_EQ(find_gltf_scene(doc, "Night"), 1);
    EXPECT_EQ(find_gltf_scene(doc, "0"), 0);
    const std::string listed = " (scenes: 0 'Day', 1 'Night')";
    EXPECT_EQ(test::error_text([&] { find_gltf_scene(doc, "Dusk"); }),
              path + ": no scene 'Dusk'" + listed);
    EXPECT_EQ(test::error_text([&] { find_gltf_scene(doc, "2"); }),
              path + ": no scene '2'" + listed);
    EXPECT_EQ(test::error_text([&] { find_gltf_scene(doc, "-1"); }),
              path + ": no scene '-1'" + listed);
    GltfSceneOptions options;
    options.scene = "Dusk";
    EXPECT_EQ(test::error_text([&] { GltfScene::open(path, options); }),
              path + ": no scene 'Dusk'" + listed);

    // Unnamed scenes are listed as such, and an empty selector never matches their "" name.
    const std::string unnamed = test::write_two_scene_gltf(dir, "unnamed", 0, false);
    const GltfDocument unnamed_doc = GltfDocument::load(unnamed);
    EXPECT_EQ(test::error_text([&] { find_gltf_scene(unnamed_doc, ""); }),
              unnamed + ": no scene '' (scenes: 0 (unnamed), 1 (unnamed))");

    // A file without "scenes" (it shows every root node) has nothing to choose.
    test::BinaryBuffer bin;
    bin.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string none = test::write_gltf(dir, "none", bin, R"(
"bufferViews": [{"buffer": 0, "byteLength": 36}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
"meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"nodes": [{"mesh": 0}]
)");
    EXPECT_EQ(GltfScene::open(none).triangle_count(), 1u);
    options.scene = "0";
    EXPECT_EQ(test::error_text([&] { GltfScene::open(none, options); }),
              none + ": no scene '0': the file has none");
}

// Every shared glTF asset opens, and its first, middle and last frames are finite with the
// triangle count of the data README.
TEST(GltfScene, EverySharedAssetEvaluatesFinitely) {
    const std::pair<const char*, std::size_t> assets[] = {
        {"AnimatedCube/AnimatedCube.gltf", 12},
        {"AnimatedMorphCube/AnimatedMorphCube.glb", 12},
        {"AnimatedTriangle/AnimatedTriangle.gltf", 1},
        {"AttenuationTest/AttenuationTest.glb", 292},
        {"Box/Box.glb", 12},
        {"BoxAnimated/BoxAnimated.glb", 254},
        {"Cameras/Cameras.gltf", 2},
        {"CesiumMan/CesiumMan.glb", 4672},
        {"CesiumMilkTruck/CesiumMilkTruck.glb", 3624},
        {"Duck/Duck.glb", 4212},
        {"InterpolationTest/InterpolationTest.glb", 110},
        {"MorphPrimitivesTest/MorphPrimitivesTest.glb", 32},
        {"RiggedFigure/RiggedFigure.glb", 256},
        {"RiggedSimple/RiggedSimple.glb", 188},
        {"SimpleMorph/SimpleMorph.gltf", 1},
        {"SimpleSkin/SimpleSkin.gltf", 8},
        {"SimpleSparseAccessor/SimpleSparseAccessor.gltf", 12},
        {"Triangle/Triangle.gltf", 1}};
    for (const auto& [relative, count] : assets) {
        const GltfScene scene = GltfScene::open(test::data_path(std::string("gltf/") + relative));
        for (double t : {0.0, 0.5 * scene.duration_s(), scene.duration_s()}) {
            const FrameScene f = scene.evaluate(t);
            EXPECT_EQ(f.triangles.size(), count) << relative;
            EXPECT_EQ(f.material_ids.size(), count) << relative;
            for (std::uint32_t id : f.material_ids) ASSERT_LT(id, f.materials.size()) << relative;
            const test::Bounds b = test::bounds_of(f.triangles);
            for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(b.extent(a))) << relative;
        }
    }
}

}  // namespace
}  // namespace reel
