// reel info's library side (renderer/job/scene_info.h) on glTF assets, builtins and a generated OBJ
// sequence; the JSON parses and agrees with the text.

#include "renderer/job/scene_info.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "tests/support/error_text.h"
#include "tests/support/obj_sequence_files.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

std::string data(const std::string& relative) {
    return std::string(REEL_SHARED_DATA_DIR) + "/" + relative;
}

TEST(SceneInfo, BoxAnimatedListsItsAnimationAndFrames) {
    const SceneInfo info = scene_info(data("gltf/BoxAnimated/BoxAnimated.glb"));
    EXPECT_EQ(info.kind, "gltf");
    ASSERT_EQ(info.animations.size(), 1u);
    EXPECT_TRUE(info.animations[0].chosen);
    EXPECT_NEAR(info.animations[0].duration_s, 3.708329916000366, 1e-9);
    ASSERT_EQ(info.animations[0].channels.size(), 2u);
    EXPECT_EQ(info.frames.size(), 89u);  // round(3.708 s * 24 fps)
    EXPECT_EQ(info.sampled_frames.size(), 50u);
    EXPECT_EQ(info.sampled_frames.front(), 0);
    EXPECT_EQ(info.sampled_frames.back(), 88);
    EXPECT_EQ(info.triangles_min, 254u);
    EXPECT_EQ(info.triangles_max, 254u);
    EXPECT_TRUE(info.features.normals);
    const std::string text = scene_info_text(info);
    EXPECT_NE(text.find("sampled at 50 of 89 frames"), std::string::npos) << text;
    EXPECT_NE(text.find("rotation LINEAR, translation LINEAR"), std::string::npos) << text;
}

TEST(SceneInfo, InterpolationTestShowsEveryInterpolation) {
    SceneInfoOptions options;
    options.fps = 10.0;
    const SceneInfo info =
        scene_info(data("gltf/InterpolationTest/InterpolationTest.glb"), options);
    ASSERT_EQ(info.animations.size(), 9u);
    EXPECT_EQ(info.animations[0].name, "Step Scale");
    EXPECT_TRUE(info.animations[0].chosen);
    EXPECT_FALSE(info.animations[1].chosen);
    std::set<std::string> interpolations;
    for (const SceneInfoAnimation& a : info.animations)
        for (const SceneInfoAnimation::Channel& c : a.channels)
            interpolations.insert(c.interpolation);
    EXPECT_EQ(interpolations, (std::set<std::string>{"CUBICSPLINE", "LINEAR", "STEP"}));
    EXPECT_EQ(info.fps, 10.0);
    EXPECT_EQ(info.frames.size(), 17u);  // round(1.667 s * 10)

    const nlohmann::json j = nlohmann::json::parse(scene_info_json(info));
    EXPECT_EQ(j["animations"].size(), 9u);
    EXPECT_EQ(j["animations"][2]["channels"][0]["interpolation"], "CUBICSPLINE");
    EXPECT_EQ(j["frame_count"], 17);
    EXPECT_EQ(j["triangles"]["max"], 110);
    EXPECT_TRUE(j["features"].is_array());
}

TEST(SceneInfo, BuiltinClipNeedsItsFeatures) {
    const SceneInfo info = scene_info("builtin:demo:detail=0.1");
    EXPECT_EQ(info.kind, "builtin-clip");
    EXPECT_EQ(info.frames.size(), 48u);
    EXPECT_TRUE(info.features.mirror && info.features.refraction && info.features.emission &&
                info.features.spot && info.features.directional && info.features.specular);
    EXPECT_FALSE(info.features.textures);
    EXPECT_EQ(info.defines, trace_defines(info.features, 6));
    EXPECT_NE(info.defines.find("-D REEL_RAY_STACK=7"), std::string::npos);
    EXPECT_EQ(info.materials.size(), 6u);
    EXPECT_EQ(info.lights.size(), 2u);
    const nlohmann::json j = nlohmann::json::parse(scene_info_json(info));
    EXPECT_EQ(j["kind"], "builtin-clip");
    EXPECT_EQ(j["materials"][4]["transmission"], 1.0);
}

TEST(SceneInfo, ExplodingMeshCountsEveryFrame) {
    const SceneInfo info = scene_info("builtin:explode:n=500");
    EXPECT_EQ(info.kind, "builtin-mesh");
    EXPECT_EQ(info.frames.size(), 48u);
    EXPECT_EQ(info.triangles_min, info.triangles_max);
    EXPECT_EQ(info.defines, "-D REEL_HAS_DIRECTIONAL");
}

TEST(SceneInfo, ObjSequenceStartsAtItsFirstFile) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path() / "whole", {2, 3, 4}, test::padded_frame_name);
    const SceneInfo info = scene_info((dir.path() / "whole" / "frame_%04d.obj").string());
    EXPECT_EQ(info.kind, "obj-sequence");
    EXPECT_EQ(info.frames, (std::vector<int>{2, 3, 4}));  // a bare pattern starts at its first file
    ASSERT_TRUE(info.obj_files.has_value());
    EXPECT_EQ(info.obj_files->first, 2);
    EXPECT_EQ(info.obj_files->second, 4);
    EXPECT_EQ(info.obj_missing, 0);
    EXPECT_EQ(info.triangles_max, 8u);
    EXPECT_TRUE(info.features.normals && info.features.refraction && info.features.specular);
    EXPECT_EQ(info.materials.size(), 2u);
    EXPECT_TRUE(info.warnings.empty());
}

TEST(SceneInfo, ObjSequenceGapsFailUnlessTheJobHolds) {
    test::ScratchDir dir;
    test::write_obj_sequence(dir.path(), {2, 3, 5}, test::padded_frame_name);
    const std::string pattern = dir / "frame_%04d.obj";
    // Frame 4 has no file and frames.missing is error.
    const std::string gap = test::error_text([&] { scene_info(pattern); });
    EXPECT_NE(gap.find("frame_0004.obj: no such file"), std::string::npos) << gap;
    test::write_text(dir / "job.yaml",
                     "scene: frame_####.obj\nframes: {start: 2, missing: hold}\nfps: 12\n");
    const SceneInfo held = scene_info(dir / "job.yaml");
    EXPECT_EQ(held.frames, (std::vector<int>{2, 3, 4, 5}));
    EXPECT_EQ(held.fps, 12.0);
    EXPECT_EQ(held.obj_missing, 1);
    ASSERT_EQ(held.warnings.size(), 1u);
    EXPECT_NE(held.warnings[0].find("frames.missing: hold"), std::string::npos);
    const nlohmann::json j = nlohmann::json::parse(scene_info_json(held));
    EXPECT_EQ(j["obj_files"]["missing"], 1);
    EXPECT_EQ(j["job"], (dir.path() / "job.yaml").string());
    EXPECT_EQ(j["frame_count"], 4);
}

TEST(SceneInfo, JobErrorsPointAtTheScene) {
    test::ScratchDir dir;
    test::write_text(dir / "job.yaml", "scene: builtin:demo:detial=2\n");
    const std::string e = test::error_text([&] { scene_info(dir / "job.yaml"); });
    EXPECT_NE(e.find("job.yaml:1:8: scene: "), std::string::npos) << e;
}

// The error scene_info() throws for `input`.
std::string info_error(const std::string& input) {
    return test::error_text([&] { scene_info(input); });
}

TEST(SceneInfo, GltfJobShowsItsChosenSceneAndListsTheScenes) {
    // Scene 0 'Day' (1 triangle, the file's default) and scene 1 'Night' (2 triangles).
    test::ScratchDir dir;
    const std::string gltf = test::write_two_scene_gltf(dir, "scenes", 0);
    const SceneInfo plain = scene_info(gltf);
    ASSERT_EQ(plain.scenes.size(), 2u);
    EXPECT_TRUE(plain.scenes[0].chosen);
    EXPECT_FALSE(plain.scenes[1].chosen);
    EXPECT_EQ(plain.triangles_max, 1u);

    for (const char* choice : {"1", "Night"}) {
        const std::string job =
            dir.write("job.yaml", "scene: scenes.gltf\ngltf_scene: " + std::string(choice) + "\n");
        const SceneInfo info = scene_info(job);
        ASSERT_EQ(info.scenes.size(), 2u) << choice;
        EXPECT_EQ(info.scenes[1].name, "Night");
        EXPECT_FALSE(info.scenes[0].chosen) << choice;
        EXPECT_TRUE(info.scenes[1].chosen) << choice;
        EXPECT_EQ(info.triangles_min, 2u) << choice;
        EXPECT_EQ(info.triangles_max, 2u) << choice;
        const std::string text = scene_info_text(info);
        EXPECT_NE(text.find("scenes       2\n    0 'Day'\n  * 1 'Night'\n"), std::string::npos)
            << text;
        EXPECT_NE(text.find("scene 1 'Night'"), std::string::npos) << text;  // the description
        const nlohmann::json j = nlohmann::json::parse(scene_info_json(info));
        ASSERT_EQ(j["scenes"].size(), 2u);
        EXPECT_EQ(j["scenes"][1]["name"], "Night");
        EXPECT_EQ(j["scenes"][1]["chosen"], true);
        EXPECT_EQ(j["scenes"][0]["chosen"], false);
    }
    // Not a glTF: no scenes to list.
    EXPECT_TRUE(scene_info("builtin:explode:n=50").scenes.empty());
}

TEST(SceneInfo, GltfSceneErrorsPointAtTheJobsScene) {
    test::ScratchDir dir;
    const std::string gltf = test::write_two_scene_gltf(dir, "scenes", 0);
    const std::string job = dir.write("job.yaml", "scene: scenes.gltf\ngltf_scene: Dusk\n");
    EXPECT_EQ(info_error(job),
              job + ":1:8: scene: " + gltf + ": no scene 'Dusk' (scenes: 0 'Day', 1 'Night')");
    const std::string index = dir.write("index.yaml", "scene: scenes.gltf\ngltf_scene: 7\n");
    EXPECT_EQ(info_error(index),
              index + ":1:8: scene: " + gltf + ": no scene '7' (scenes: 0 'Day', 1 'Night')");
    const std::string builtin = dir.write("builtin.yaml", "scene: builtin:demo\ngltf_scene: 1\n");
    EXPECT_EQ(info_error(builtin), builtin +
                                       ":1:8: scene: builtin:demo: has no glTF scene '1' (scenes "
                                       "are chosen in glTF files only)");
}

}  // namespace
}  // namespace reel
