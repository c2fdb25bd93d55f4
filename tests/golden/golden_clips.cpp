#include "tests/golden/golden_clips.h"

#include <cstdio>
#include <filesystem>

namespace reel::golden {
namespace {

std::string asset(const std::string& relative) {
    return std::string(REEL_SHARED_DATA_DIR) + "/gltf/" + relative;
}

// ../shared/data has no per-frame OBJ sequence (its README: none found with a clear licence),
// so the OBJ clip uses the repository's example sequence, configs/obj-sequence/frames/ (12
// committed files from make_frames.py; the same files `reel render configs/obj-sequence`
// renders).
std::string repo_file(const std::string& relative) {
    return std::string(REEL_SOURCE_DIR) + "/" + relative;
}

// A job without output: section. `frames` is "start, end, step" at the default 24 fps.
std::string job(const std::string& scene, const std::string& frames, int width, int height, int spp,
                const std::string& extra = "") {
    return "scene: \"" + scene + "\"\nframes: {" + frames +
           "}\nimage: {width: " + std::to_string(width) + ", height: " + std::to_string(height) +
           ", spp: " + std::to_string(spp) + "}\nrender: {max_depth: 4}\n" + extra;
}

// Regression thresholds, re-rendering with the same builder: the bar, fail if more than
// 0.1% of the pixels differ by more than 0.01 or any by more than 0.1. On one machine the
// render is deterministic (measured: byte-identical EXRs), so the margin is only for PoCL on
// another CPU or LLVM version, where a math built-in (sqrt, pow in the highlight, the texture
// filter) may round differently by an ulp: 0.01 is ten half-float steps at 1.0.
const CompareThresholds kRegression = tolerance(0.01, 0.001, 0.1);
// The device (float, Woop-Benthin-Wald watertight test, offsets from an error bound) against
// the double-precision reference (Moeller-Trumbore, relative offsets), through the half-float
// golden. Measured on every clip: no pixel over 0.02, max error 1.2e-3 (demo) but for one
// pixel of obj_sequence at 0.019 (one of its two samples differs by 0.038), mean < 1e-4.
// A pixel differs when a channel is off by more than 0.02 (tests/renderer/tracer_test.cpp's
// bar); at most 0.1% may, for silhouette samples whose hit flips between float and double,
// and those may be off by at most a quarter (half a sample at 2 spp of an edge of contrast
// 0.5), so a wrong colour, light or texture anywhere fails.
const CompareThresholds kReference = tolerance(0.02, 0.001, 0.25);

// Every clip is held to the same two bars.
GoldenClip clip(const std::string& name, const std::string& job_yaml) {
    return {name, job_yaml, kRegression, kReference};
}

// InterpolationTest.glb holds one animation per interpolation mode and property; a clip picks
// one by name.
std::string interpolation_job(const std::string& animation) {
    return job(asset("InterpolationTest/InterpolationTest.glb"), "start: 0, end: 30, step: 10", 96,
               64, 1, "animation: \"" + animation + "\"\n");
}

}  // namespace

const std::vector<GoldenClip>& golden_clips() {
    static const std::vector<GoldenClip> clips = {
        // Node TRS animation (rotation + translation of two boxes), 3.7 s.
        clip("box_animated",
             job(asset("BoxAnimated/BoxAnimated.glb"), "start: 0, end: 66, step: 22", 96, 64, 2)),
        // Rotation keyframes, textured base colour, 2 s.
        clip("animated_cube", job(asset("AnimatedCube/AnimatedCube.gltf"),
                                  "start: 0, end: 36, step: 12", 64, 64, 2)),
        // Morph-target weights, 4.2 s.
        clip("animated_morph_cube", job(asset("AnimatedMorphCube/AnimatedMorphCube.glb"),
                                        "start: 0, end: 75, step: 25", 64, 64, 2)),
        // One triangle rotating (0.25 s steps), 1 s.
        clip("animated_triangle", job(asset("AnimatedTriangle/AnimatedTriangle.gltf"),
                                      "start: 0, end: 18, step: 6", 64, 64, 1)),
        // Skinned, textured character walking, 2 s.
        clip("cesium_man",
             job(asset("CesiumMan/CesiumMan.glb"), "start: 0, end: 36, step: 12", 96, 64, 2)),
        // Wheel rotation on a textured truck, 1.25 s.
        clip("cesium_milk_truck", job(asset("CesiumMilkTruck/CesiumMilkTruck.glb"),
                                      "start: 0, end: 24, step: 8", 160, 90, 2)),
        // One clip per interpolation mode: STEP, LINEAR (slerp) and CUBICSPLINE.
        clip("interpolation_step_scale", interpolation_job("Step Scale")),
        clip("interpolation_linear_rotation", interpolation_job("Linear Rotation")),
        clip("interpolation_cubic_translation", interpolation_job("CubicSpline Translation")),
        // Skinning with a joint hierarchy, 1.25 s.
        clip("rigged_figure",
             job(asset("RiggedFigure/RiggedFigure.glb"), "start: 0, end: 24, step: 8", 64, 96, 2)),
        // Two-joint skinned cylinder, 2.1 s.
        clip("rigged_simple",
             job(asset("RiggedSimple/RiggedSimple.glb"), "start: 0, end: 45, step: 15", 64, 96, 2)),
        // Morph weights on one triangle, 4 s.
        clip("simple_morph",
             job(asset("SimpleMorph/SimpleMorph.gltf"), "start: 0, end: 72, step: 24", 64, 64, 1)),
        // A skinned strip, 5.5 s.
        clip("simple_skin",
             job(asset("SimpleSkin/SimpleSkin.gltf"), "start: 0, end: 120, step: 40", 64, 64, 1)),
        // The default job's clip at low detail: mirror, glass, spot + sun, emission, 2 s loop.
        clip("demo", job("builtin:demo:detail=0.1", "start: 0, end: 36, step: 12", 128, 72, 2)),
        // Animated builtin meshes (grey Lambert, framing camera, default light).
        clip("wave", job("builtin:wave:n=2000", "start: 0, end: 36, step: 12", 96, 64, 2)),
        // Bounds grow by 1e6 over 1 s (frame 24): the camera frames each frame's bounds.
        clip("explode", job("builtin:explode:n=2000", "start: 0, end: 24, step: 8", 96, 64, 2)),
        // Per-frame OBJ files with their .mtl: vertex normals, Kd, Ks/Ns highlights and an
        // illum 3 mirror; a new mesh is loaded for every frame (files 1, 4, 7, 10; the files
        // start at 1, as exporters write them). The example job's point light beside the
        // sequence's default key light, so the shadows of two lights cross. A camera of its
        // own: the framing camera frames the 8 x 8 ground, where the blob is 20 pixels wide.
        clip("obj_sequence",
             job(repo_file("configs/obj-sequence/frames/blob_####.obj"),
                 "start: 1, end: 10, step: 3", 96, 54, 2,
                 "camera: {position: [0.8, 2.6, 4.6], look_at: [0.8, 0.9, 0], fov_y: 40}\n"
                 "lights:\n  - {type: point, position: [3, 5, 4], intensity: 40}\n")),
    };
    return clips;
}

Job golden_job(const GoldenClip& clip, const std::string& out_dir, const std::string& builder,
               const std::vector<std::string>& extra) {
    std::vector<std::string> sets = {"output.dir=" + out_dir, "output.half=true",
                                     "bvh.builder=" + builder};
    sets.insert(sets.end(), extra.begin(), extra.end());
    return parse_job(clip.job_yaml,
                     std::string(REEL_SOURCE_DIR) + "/tests/golden/" + clip.name + ".yaml", sets);
}

std::vector<int> golden_frames(const Job& job) {
    // Every clip sets frames.end, so the scene's length is not needed.
    return job_frame_list(job, 0.0);
}

std::string golden_path(const std::string& root, const GoldenClip& clip, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.exr", frame);
    return (std::filesystem::path(root) / "images" / clip.name / name).string();
}

}  // namespace reel::golden
