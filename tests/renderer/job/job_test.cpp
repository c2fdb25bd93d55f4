// Job files: defaults, strict validation with file:line:column: key errors, --set, paths.

#include "renderer/job/job.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// The message of the Error parse_job() throws; a failure and "" when it accepts the job.
std::string job_error(const std::string& yaml, const std::vector<std::string>& sets = {},
                      const std::string& path = "/jobs/job.yaml") {
    return test::error_text([&] { parse_job(yaml, path, sets); });
}

Job job_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
    return parse_job(yaml, "/jobs/job.yaml", sets);
}

constexpr const char* kDemo = "scene: builtin:demo\n";

TEST(Job, DefaultsForEverythingButScene) {
    const Job job = job_of(kDemo);
    EXPECT_EQ(job.path, "/jobs/job.yaml");
    EXPECT_EQ(job.scene, "builtin:demo");
    EXPECT_EQ(job.animation_index, 0);
    EXPECT_TRUE(job.animation_name.empty());
    EXPECT_FALSE(job.gltf_scene_index.has_value());
    EXPECT_TRUE(job.gltf_scene_name.empty());
    EXPECT_EQ(job.frames.start, 0);
    EXPECT_FALSE(job.frames.end.has_value());
    EXPECT_EQ(job.frames.step, 1);
    EXPECT_EQ(job.fps, 24.0);
    EXPECT_FALSE(job.camera.gltf || job.camera.pose);
    EXPECT_EQ(job.render.width, 640);
    EXPECT_EQ(job.render.height, 360);
    EXPECT_EQ(job.render.spp, 4);
    EXPECT_EQ(job.render.max_depth, 6);
    EXPECT_EQ(job.render.background, glm::vec3(0.05f, 0.05f, 0.08f));
    EXPECT_FLOAT_EQ(job.render.ambient, 0.03f);
    EXPECT_TRUE(job.lights.empty());
    EXPECT_EQ(job.builder, "gpu");
    EXPECT_EQ(job.bvh.bins, 16);
    EXPECT_EQ(job.bvh.leaf_size, 4);
    EXPECT_EQ(job.device.type, DeviceType::any);
    EXPECT_EQ(job.output.dir, "/jobs/out");
    EXPECT_EQ(job.output.pattern, "frame_%04d.exr");
    EXPECT_EQ(job.output.stats, "stats.csv");
    EXPECT_TRUE(job.output.half);
    EXPECT_FALSE(job.output.preview);
    EXPECT_EQ(frame_path(job, 7), "/jobs/out/frame_0007.exr");
    EXPECT_EQ(stats_path(job), "/jobs/out/stats.csv");
}

TEST(Job, ReadsEveryKey) {
    const Job job = job_of(R"(
scene: builtin:demo:detail=0.5
animation: walk
gltf_scene: Night
frames: {start: 2, end: 10, step: 4}
fps: 30
camera: {position: [1, 2, 3], look_at: [0, 1, 0], up: [0, 1, 0], fov_y: 50}
image: {width: 320, height: 200, spp: 9}
render: {max_depth: 3, background: [0, 0.5, 1], ambient: 0.1}
lights:
  - {type: spot, position: [0, 5, 0], direction: [0, -2, 0], color: [1, 0.5, 0.25],
     intensity: 100, inner_cone: 10, outer_cone: 20}
  - {type: directional, direction: [0, -1, 0], intensity: 2}
bvh: {builder: binned-cpu, bins: 32, top_bins: 48, top_bins_threshold: 2048, leaf_size: 2,
      max_leaf_size: 8, k_traversal: 1.5, k_intersect: 2, large_threshold: 40000,
      small_threshold: 128, max_depth: 48}
device: {type: cpu, platform: rusticl}
output: {dir: renders, pattern: "f%d.exr", stats: s.csv, half: false, preview: yes}
)");
    EXPECT_EQ(job.scene, "builtin:demo:detail=0.5");
    EXPECT_EQ(job.animation_name, "walk");
    EXPECT_EQ(job.gltf_scene_name, "Night");
    EXPECT_FALSE(job.gltf_scene_index.has_value());
    EXPECT_EQ(job.frames.start, 2);
    EXPECT_EQ(job.frames.end, 10);
    EXPECT_EQ(job.frames.step, 4);
    EXPECT_EQ(job.fps, 30.0);
    ASSERT_TRUE(job.camera.pose);
    EXPECT_EQ(job.camera.pose->position, glm::vec3(1, 2, 3));
    EXPECT_EQ(job.camera.pose->fov_y, 50.0f);
    EXPECT_EQ(job.render.width, 320);
    EXPECT_EQ(job.render.spp, 9);
    EXPECT_EQ(job.render.max_depth, 3);
    ASSERT_EQ(job.lights.size(), 2u);
    EXPECT_EQ(job.lights[0].type, LightType::spot);
    EXPECT_EQ(job.lights[0].direction, glm::vec3(0, -1, 0));  // normalised
    EXPECT_NEAR(job.lights[0].outer_cone, 20.0 * 3.14159265 / 180.0, 1e-6);
    EXPECT_EQ(job.lights[1].type, LightType::directional);
    EXPECT_EQ(job.builder, "binned-cpu");
    EXPECT_EQ(job.bvh.bins, 32);
    EXPECT_EQ(job.bvh.top_bins, 48);
    EXPECT_EQ(job.bvh.top_bins_threshold, 2048);
    EXPECT_EQ(job.bvh.leaf_size, 2);
    EXPECT_EQ(job.bvh.max_leaf_size, 8);
    EXPECT_EQ(job.bvh.k_traversal, 1.5f);
    EXPECT_EQ(job.bvh.k_intersect, 2.0f);
    EXPECT_EQ(job.bvh.large_threshold, 40000);
    EXPECT_EQ(job.bvh.small_threshold, 128);
    EXPECT_EQ(job.bvh.max_depth, 48);
    EXPECT_EQ(job.device.type, DeviceType::cpu);
    EXPECT_EQ(job.device.platform, "rusticl");
    EXPECT_EQ(job.output.dir, "/jobs/renders");
    EXPECT_FALSE(job.output.half);
    EXPECT_TRUE(job.output.preview);
    EXPECT_EQ(frame_path(job, 12), "/jobs/renders/f12.exr");
    EXPECT_EQ(job_frame_list(job, 0.0), (std::vector<int>{2, 6, 10}));
}

TEST(Job, UnknownKeySuggestsTheNearestKey) {
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {widht: 3}\n"),
              "/jobs/job.yaml:2:9: image.widht: unknown key 'widht' (did you mean 'width'?)");
    EXPECT_EQ(job_error("scene: builtin:demo\nouput: {dir: x}\n"),
              "/jobs/job.yaml:2:1: ouput: unknown key 'ouput' (did you mean 'output'?)");
    // A key of another section is pointed at by its full path.
    EXPECT_EQ(job_error("scene: builtin:demo\nspp: 4\n"),
              "/jobs/job.yaml:2:1: spp: unknown key 'spp' (did you mean 'image.spp'?)");
    // Nothing near: the known keys are listed.
    EXPECT_NE(
        job_error("scene: builtin:demo\nframes: {zzzzzz: 1}\n")
            .find(
                "frames.zzzzzz: unknown key 'zzzzzz' (known keys here: start, end, step, missing)"),
        std::string::npos);
    EXPECT_NE(job_error("scene: builtin:demo\nlights: [{type: point, intensty: 3}]\n")
                  .find("2:24: lights.0.intensty: unknown key 'intensty' (did you mean "
                        "'intensity'?)"),
              std::string::npos);
}

TEST(Job, WrongTypesNameFileLineAndKey) {
    EXPECT_EQ(job_error("scene: builtin:demo\nimage:\n  width: abc\n"),
              "/jobs/job.yaml:3:10: image.width: expected an integer, got 'abc'");
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {width: \"640\"}\n"),
              "/jobs/job.yaml:2:16: image.width: expected an integer, got the quoted string "
              "\"640\"");
    EXPECT_EQ(job_error("scene: builtin:demo\nfps: fast\n"),
              "/jobs/job.yaml:2:6: fps: expected a finite number, got 'fast'");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {half: maybe}\n"),
              "/jobs/job.yaml:2:16: output.half: expected true or false, got 'maybe'");
    EXPECT_EQ(job_error("scene: builtin:demo\nrender: {background: [1, 2]}\n"),
              "/jobs/job.yaml:2:22: render.background: expected a list of 3 numbers [x, y, z], "
              "got a list");
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: 640\n"),
              "/jobs/job.yaml:2:8: image: expected a mapping of keys, got '640'");
    EXPECT_EQ(job_error("scene: [a, b]\n"),
              "/jobs/job.yaml:1:8: scene: expected a non-empty string, got a list");
    EXPECT_EQ(job_error("scene: builtin:demo\nfps: .inf\n"),
              "/jobs/job.yaml:2:6: fps: expected a finite number, got '.inf'");
}

TEST(Job, OutOfRangeValuesNameFileLineAndKey) {
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {width: 0}\n"),
              "/jobs/job.yaml:2:16: image.width: must be 1..16384 (got 0)");
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {height: 100000}\n"),
              "/jobs/job.yaml:2:17: image.height: must be 1..16384 (got 100000)");
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {spp: 0}\n"),
              "/jobs/job.yaml:2:14: image.spp: must be 1..4096 (got 0)");
    EXPECT_EQ(job_error("scene: builtin:demo\nfps: -24\n"),
              "/jobs/job.yaml:2:6: fps: must be 0.001..10000 (got -24)");
    EXPECT_EQ(job_error("scene: builtin:demo\nframes: {start: 10, end: 5}\n"),
              "/jobs/job.yaml:2:26: frames.end: must be >= frames.start (10), got 5");
    EXPECT_EQ(job_error("scene: builtin:demo\nframes: {step: 0}\n"),
              "/jobs/job.yaml:2:16: frames.step: must be 1..9999999 (got 0)");
    EXPECT_EQ(job_error("scene: builtin:demo\nrender: {max_depth: -1}\n"),
              "/jobs/job.yaml:2:21: render.max_depth: must be 0..64 (got -1)");
    EXPECT_EQ(job_error("scene: builtin:demo\nrender: {ambient: -0.5}\n"),
              "/jobs/job.yaml:2:19: render.ambient: must be 0..1000000000 (got -0.5)");
}

TEST(Job, BvhSettingsAreCheckedByBuildSettingsValidate) {
    EXPECT_EQ(job_error("scene: builtin:demo\nbvh:\n  bins: 2\n"),
              "/jobs/job.yaml:3:9: bvh.bins: must be 4..64 (got 2)");
    EXPECT_EQ(job_error("scene: builtin:demo\nbvh: {bins: 65}\n"),
              "/jobs/job.yaml:2:13: bvh.bins: must be 4..64 (got 65)");
    EXPECT_NE(job_error("scene: builtin:demo\nbvh: {k_intersect: 0}\n")
                  .find("/jobs/job.yaml:2:20: bvh.k_intersect: must be a positive"),
              std::string::npos);
    EXPECT_EQ(job_error("scene: builtin:demo\nbvh: {top_bins: 100}\n"),
              "/jobs/job.yaml:2:17: bvh.top_bins: must be 4..64 (got 100)");
    // A default that another key makes invalid is named, and the section is pointed at.
    EXPECT_EQ(job_error("scene: builtin:demo\nbvh: {leaf_size: 20}\n"),
              "/jobs/job.yaml:2:6: bvh.max_leaf_size: must be 20..1024 (got 16)");
    EXPECT_NE(job_error("scene: builtin:demo\nbvh: {builder: gpuu}\n")
                  .find("2:16: bvh.builder: must be one of gpu, lbvh, binned-cpu"),
              std::string::npos);
}

TEST(Job, BuilderAutoIsAcceptedInTheFileAndBySetAndWrittenBack) {
    EXPECT_EQ(job_of("scene: builtin:demo\nbvh: {builder: auto}\n").builder, kAutoBuilder);
    const Job set = job_of(kDemo, {"bvh.builder=auto"});
    EXPECT_EQ(set.builder, "auto");
    EXPECT_NE(job_to_yaml(set).find("builder: auto\n"), std::string::npos);
    EXPECT_EQ(job_of(job_to_yaml(set)).builder, "auto");
    // The choices an error lists name it too.
    EXPECT_NE(job_error(kDemo, {"bvh.builder=automatic"}).find(", auto (got 'automatic')"),
              std::string::npos);
}

TEST(Job, ChoicesSuggestTheNearestValue) {
    EXPECT_EQ(job_error("scene: builtin:demo\ndevice: {type: gpuu}\n"),
              "/jobs/job.yaml:2:16: device.type: must be one of gpu, cpu, any (got 'gpuu'); "
              "did you mean 'gpu'?");
    EXPECT_EQ(job_error("scene: builtin:demo\nlights: [{type: sun}]\n"),
              "/jobs/job.yaml:2:17: lights.0.type: must be one of point, spot, directional (got "
              "'sun')");
}

TEST(Job, AnEmptyPlatformIsAnError) {
    EXPECT_EQ(job_error("scene: builtin:demo\ndevice: {platform: \"\"}\n"),
              "/jobs/job.yaml:2:20: device.platform: expected a non-empty string, got the quoted "
              "string \"\"");
}

TEST(Job, StructuralErrors) {
    EXPECT_EQ(job_error(""),
              "/jobs/job.yaml: scene: missing required key 'scene' (a glTF/OBJ file or "
              "builtin:<name>)");
    EXPECT_EQ(job_error("scene: builtin:demo\nfps: 24\nfps: 25\n"),
              "/jobs/job.yaml:3:1: fps: key given twice");
    EXPECT_EQ(job_error("scene: builtin:demo\nimage: {width: [}\n").substr(0, 19),
              "/jobs/job.yaml:2:17");
    EXPECT_EQ(job_error("- a\n- b\n"),
              "/jobs/job.yaml:1:1: a job file is a mapping of keys (scene: ..., image: ...)");
    EXPECT_NE(job_error("scene: builtin:demo\ncamera: {gltf: 0, fov_y: 30}\n")
                  .find("2:16: camera.gltf: camera.gltf picks the scene's camera"),
              std::string::npos);
    EXPECT_NE(job_error("scene: builtin:demo\ncamera: {look_at: [0, 0, 0]}\n")
                  .find("camera.position: missing"),
              std::string::npos);
    EXPECT_NE(job_error("scene: builtin:demo\ncamera: {position: [0, 1, 0], up: [0, 2, 0], "
                        "look_at: [0, 0, 0]}\n")
                  .find("camera.up: must be non-zero and not parallel"),
              std::string::npos);
    EXPECT_NE(job_error("scene: builtin:demo\nlights: [{type: directional, position: [0, 1, "
                        "0]}]\n")
                  .find("lights.0.position: a directional light has no position"),
              std::string::npos);
    EXPECT_NE(job_error("scene: builtin:demo\nlights: [{type: spot, inner_cone: 40, "
                        "outer_cone: 30}]\n")
                  .find("lights.0.inner_cone: must not exceed outer_cone"),
              std::string::npos);
}

TEST(Job, OutputPatternIsValidated) {
    EXPECT_EQ(frame_pattern_error("frame_%04d.exr"), "");
    EXPECT_EQ(frame_pattern_error("shot%%1_%d.EXR"), "");
    EXPECT_NE(frame_pattern_error("frame.exr"), "");
    EXPECT_NE(frame_pattern_error("frame_%s.exr"), "");
    EXPECT_NE(frame_pattern_error("frame_%d_%d.exr"), "");
    EXPECT_NE(frame_pattern_error("frame_%04d.png"), "");
    EXPECT_NE(frame_pattern_error("frame_%ld.exr"), "");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {pattern: frame.exr}\n"),
              "/jobs/job.yaml:2:19: output.pattern: needs exactly one %d for the frame number "
              "(e.g. frame_%04d.exr), got 0");
    Job job = job_of("scene: builtin:demo\noutput: {pattern: \"s%%_%05d.exr\"}\n");
    EXPECT_EQ(frame_path(job, 42), "/jobs/out/s%_00042.exr");
}

TEST(Job, SetOverridesAreTypedByTheSchema) {
    const Job job =
        job_of(kDemo, {"image.width=320", "output.half=false", "render.background=[1, 0.5, 0]",
                       "fps=30", "camera={gltf: 1}", "bvh.builder=sweep", "frames.end=3",
                       "animation=2", "gltf_scene=1"});
    EXPECT_EQ(job.render.width, 320);
    EXPECT_FALSE(job.output.half);
    EXPECT_EQ(job.render.background, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(job.fps, 30.0);
    EXPECT_EQ(job.camera.gltf, 1);
    EXPECT_EQ(job.builder, "sweep");
    EXPECT_EQ(job.frames.end, 3);
    EXPECT_EQ(job.animation_index, 2);
    EXPECT_EQ(job.gltf_scene_index, 1);
    // A name, and a --set that replaces the file's index with one.
    const Job named = job_of("scene: builtin:demo\ngltf_scene: 0\n", {"gltf_scene=Night"});
    EXPECT_EQ(named.gltf_scene_name, "Night");
    EXPECT_FALSE(named.gltf_scene_index.has_value());
    // A later --set wins, and --set replaces the file's value.
    EXPECT_EQ(
        job_of("scene: builtin:demo\nimage: {width: 100}\n", {"image.width=200", "image.width=300"})
            .render.width,
        300);
    // Lights of the file can be edited by index.
    const Job lit = job_of("scene: builtin:demo\nlights: [{type: point, intensity: 1}]\n",
                           {"lights.0.intensity=5"});
    EXPECT_EQ(lit.lights.at(0).intensity, 5.0f);
}

TEST(Job, SetErrorsNameTheOverride) {
    EXPECT_EQ(job_error(kDemo, {"image.width=abc"}),
              "--set image.width=abc: image.width: expected an integer, got 'abc'");
    EXPECT_EQ(job_error(kDemo, {"image.width=0"}),
              "--set image.width=0: image.width: must be 1..16384 (got 0)");
    EXPECT_EQ(job_error(kDemo, {"image.widht=3"}),
              "--set image.widht=3: image.widht: unknown key (did you mean 'image.width'?)");
    EXPECT_EQ(job_error(kDemo, {"imagewidth"}),
              "--set imagewidth: expected key.path=value (e.g. image.width=320)");
    EXPECT_EQ(job_error(kDemo, {"bvh.bins=100"}),
              "--set bvh.bins=100: bvh.bins: must be 4..64 (got 100)");
    EXPECT_NE(job_error(kDemo, {"lights.0.intensity=5"}).find("needs an existing light"),
              std::string::npos);
    EXPECT_NE(job_error(kDemo, {"render.background=[1, 2"}).find("not valid YAML"),
              std::string::npos);
}

TEST(Job, MovieIsOffByDefaultAndTrueMeansMp4AndContactSheet) {
    EXPECT_FALSE(job_of(kDemo).output.movie.has_value());
    EXPECT_FALSE(job_of(kDemo).output.writes_previews());
    EXPECT_FALSE(job_of("scene: builtin:demo\noutput: {movie: false}\n").output.movie);
    const Job job = job_of("scene: builtin:demo\noutput: {movie: true}\n");
    ASSERT_TRUE(job.output.movie.has_value());
    EXPECT_TRUE(job.output.movie->mp4);
    EXPECT_FALSE(job.output.movie->gif);
    EXPECT_TRUE(job.output.movie->contact_sheet);
    EXPECT_EQ(job.output.movie->every, 0);
    // The movie is made from the PNG previews, so the frame loop writes them.
    EXPECT_FALSE(job.output.preview);
    EXPECT_TRUE(job.output.writes_previews());
}

TEST(Job, MovieMappingSetsEachKey) {
    const Job job = job_of(R"(
scene: builtin:demo
output:
  movie: {mp4: false, gif: true, contact_sheet: false, every: 3}
)");
    ASSERT_TRUE(job.output.movie.has_value());
    EXPECT_FALSE(job.output.movie->mp4);
    EXPECT_TRUE(job.output.movie->gif);
    EXPECT_FALSE(job.output.movie->contact_sheet);
    EXPECT_EQ(job.output.movie->every, 3);
    // An empty mapping is the defaults, like `movie: true`.
    EXPECT_TRUE(job_of("scene: builtin:demo\noutput: {movie: {}}\n").output.movie->mp4);
}

TEST(Job, MovieErrorsNameFileLineAndKey) {
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: {mp5: true}}\n"),
              "/jobs/job.yaml:2:18: output.movie.mp5: unknown key 'mp5' (did you mean 'mp4'?)");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: {gif: sometimes}}\n"),
              "/jobs/job.yaml:2:23: output.movie.gif: expected true or false, got 'sometimes'");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: {every: -1}}\n"),
              "/jobs/job.yaml:2:25: output.movie.every: must be 0..9999999 (got -1)");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: [mp4]}\n"),
              "/jobs/job.yaml:2:17: output.movie: expected true, false or a mapping {mp4, gif, "
              "contact_sheet, every}");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: yes please}\n"),
              "/jobs/job.yaml:2:17: output.movie: expected true or false, got 'yes please'");
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {movie: {mp4: false, contact_sheet: no}}\n"),
              "/jobs/job.yaml:2:17: output.movie: makes nothing: mp4, gif and contact_sheet are "
              "all false (movie: false turns it off)");
    // A movie key at the wrong level is pointed at by its full path.
    EXPECT_EQ(job_error("scene: builtin:demo\noutput: {gif: true}\n"),
              "/jobs/job.yaml:2:10: output.gif: unknown key 'gif' (did you mean "
              "'output.movie.gif'?)");
}

TEST(Job, MovieKeysCanBeSet) {
    const Job on = job_of(kDemo, {"output.movie=true"});
    EXPECT_TRUE(on.output.movie && on.output.movie->mp4);
    // A key of the mapping turns the movie on, the other keys at their defaults.
    const Job gif = job_of(kDemo, {"output.movie.gif=true", "output.movie.every=2"});
    ASSERT_TRUE(gif.output.movie.has_value());
    EXPECT_TRUE(gif.output.movie->gif);
    EXPECT_TRUE(gif.output.movie->mp4);
    EXPECT_EQ(gif.output.movie->every, 2);
    const Job off =
        job_of("scene: builtin:demo\noutput: {movie: {gif: true}}\n", {"output.movie=false"});
    EXPECT_FALSE(off.output.movie.has_value());
    EXPECT_EQ(job_error(kDemo, {"output.movie.gfi=true"}),
              "--set output.movie.gfi=true: output.movie.gfi: unknown key (did you mean "
              "'output.movie.gif'?)");
    EXPECT_EQ(job_error(kDemo, {"output.movie.gif=maybe"}),
              "--set output.movie.gif=maybe: output.movie.gif: expected true or false, got "
              "'maybe'");
    EXPECT_NE(job_error(kDemo, {"image.width.x=1"}).find("unknown key"), std::string::npos);
    // A key below a section that the file wrote as a list: the schema's error, not a crash.
    EXPECT_NE(
        job_error("scene: builtin:demo\noutput: [1]\n", {"output.movie.gif=true"}).find("output"),
        std::string::npos);
}

TEST(Job, RelativePathsResolveAgainstTheJobFolder) {
    ScratchDir dir;
    fs::create_directories(dir.path() / "jobs" / "meshes");
    test::write_text(dir / "jobs/meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string job_file = dir / "jobs/job.yaml";
    test::write_text(job_file, "scene: meshes/tri.obj\noutput: {dir: ../renders/a}\n");
    const Job job = load_job(job_file);
    EXPECT_EQ(job.path, job_file);
    EXPECT_EQ(job.scene, (dir.path() / "jobs/meshes/tri.obj").string());
    EXPECT_EQ(job.output.dir, (dir.path() / "renders/a").string());
    EXPECT_EQ(job.scene_loc.line, 1);

    // builtin: specs are not paths; absolute paths stay as they are.
    test::write_text(job_file, "scene: builtin:sphere-field\noutput: {dir: /abs/out}\n");
    EXPECT_EQ(load_job(job_file).scene, "builtin:sphere-field");
    EXPECT_EQ(load_job(job_file).output.dir, "/abs/out");

    // --set paths are the shell user's: relative to the current folder.
    const Job set = load_job(job_file, {"output.dir=rel/x"});
    EXPECT_EQ(set.output.dir, (fs::current_path() / "rel/x").lexically_normal().string());

    // A scene file that does not exist is caught with the job, before any work.
    test::write_text(job_file, "fps: 24\nscene: meshes/missing.obj\n");
    try {
        load_job(job_file);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), job_file + ":2:8: scene: no such file: " +
                                             (dir.path() / "jobs/meshes/missing.obj").string());
        EXPECT_EQ(e.loc().line, 2);
        EXPECT_EQ(e.loc().key, "scene");
    }

    // So is a path the file system rejects, with its reason (a name longer than NAME_MAX
    // escaped as std::filesystem::filesystem_error: found by reel_job_fuzzer).
    const std::string long_name(300, 'a');
    test::write_text(job_file, "scene: " + long_name + ".obj\n");
    EXPECT_EQ(test::error_text([&] { load_job(job_file); }),
              job_file + ":1:8: scene: File name too long: " +
                  (dir.path() / "jobs" / (long_name + ".obj")).string());
}

TEST(Job, LoadJobNamesAMissingFile) {
    EXPECT_EQ(test::error_text([] { load_job("/nonexistent/job.yaml"); }),
              "/nonexistent/job.yaml: cannot open the job file");
}

TEST(Job, ResolvedYamlParsesBackToTheSameJob) {
    const Job a = job_of(R"(
scene: builtin:demo
frames: {start: 1, end: 5, missing: hold}
camera: {position: [1, 2, 3], look_at: [0, 0.25, 0], fov_y: 33}
render: {background: [0.1, 0.2, 0.3]}
lights: [{type: spot, position: [0, 4, 0], direction: [0, -1, 0], inner_cone: 12.5, outer_cone: 30}]
bvh: {bins: 8, top_bins: 32, k_traversal: 0.7}
device: {platform: pocl}
output: {dir: out/x, preview: true, movie: {gif: true, every: 5}}
)");
    const std::string yaml = job_to_yaml(a);
    const Job b = parse_job(yaml, "/elsewhere/job.yaml");
    EXPECT_EQ(job_to_yaml(b), yaml);
    EXPECT_EQ(b.output.dir, "/jobs/out/x");  // absolute once resolved
    EXPECT_EQ(b.camera.pose->look_at, glm::vec3(0, 0.25f, 0));
    EXPECT_EQ(b.render.background, a.render.background);
    EXPECT_EQ(b.lights.at(0).inner_cone, a.lights.at(0).inner_cone);
    EXPECT_EQ(b.bvh.k_traversal, 0.7f);
    EXPECT_EQ(b.bvh.top_bins, 32);
    EXPECT_EQ(b.device.platform, "pocl");
    EXPECT_EQ(job_to_yaml(job_of(kDemo)).find("platform"), std::string::npos);
    EXPECT_NE(yaml.find("inner_cone: 12.5"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("movie: {mp4: true, gif: true, contact_sheet: true, every: 5}"),
              std::string::npos)
        << yaml;
    EXPECT_NE(job_to_yaml(job_of(kDemo)).find("movie: false"), std::string::npos);
}

TEST(Job, FrameRanges) {
    const FrameRange r = parse_frame_range("3-10:2");
    EXPECT_EQ(r.start, 3);
    EXPECT_EQ(r.end, 10);
    EXPECT_EQ(r.step, 2);
    EXPECT_EQ(parse_frame_range("7").end, 7);
    EXPECT_THROW(parse_frame_range("10-5"), Error);
    EXPECT_THROW(parse_frame_range("0-10:0"), Error);
    EXPECT_THROW(parse_frame_range("a-b"), Error);
    EXPECT_THROW(parse_frame_range("-3"), Error);

    Job job = job_of(kDemo);
    EXPECT_EQ(job_frame_list(job, 2.0).size(), 48u);  // the scene's length at 24 fps
    EXPECT_EQ(job_frame_list(job, 2.0).back(), 47);
    EXPECT_EQ(job_frame_list(job, 0.0), std::vector<int>{0});  // static: one frame
    job.frames = parse_frame_range("3-10:2");
    EXPECT_EQ(job_frame_list(job, 2.0), (std::vector<int>{3, 5, 7, 9}));
}

TEST(Job, FramesMissingChoosesErrorOrHold) {
    EXPECT_EQ(job_of("scene: builtin:demo\n").missing_frames, MissingFrames::error);
    const Job hold = job_of("scene: builtin:demo\nframes: {missing: hold}\n");
    EXPECT_EQ(hold.missing_frames, MissingFrames::hold);
    EXPECT_EQ(sequence_options(hold).missing, MissingFrames::hold);
    EXPECT_NE(job_error("scene: builtin:demo\nframes: {missing: skip}\n")
                  .find("job.yaml:2:19: frames.missing"),
              std::string::npos);
    // --frames replaces the range, not the policy.
    Job job = hold;
    job.frames = parse_frame_range("2-4");
    EXPECT_EQ(sequence_options(job).missing, MissingFrames::hold);
}

TEST(Job, TexturesChoosesErrorOrSkipBroken) {
    EXPECT_EQ(job_of("scene: builtin:demo\n").broken_textures, BrokenTextures::error);
    EXPECT_EQ(sequence_options(job_of("scene: builtin:demo\n")).broken_textures,
              BrokenTextures::error);
    const Job skip = job_of("scene: builtin:demo\ntextures: skip-broken\n");
    EXPECT_EQ(skip.broken_textures, BrokenTextures::skip);
    EXPECT_EQ(sequence_options(skip).broken_textures, BrokenTextures::skip);
    EXPECT_EQ(job_of("scene: builtin:demo\ntextures: error\n").broken_textures,
              BrokenTextures::error);
    EXPECT_EQ(job_of(kDemo, {"textures=skip-broken"}).broken_textures, BrokenTextures::skip);
    EXPECT_EQ(job_error("scene: builtin:demo\ntextures: skip\n"),
              "/jobs/job.yaml:2:11: textures: must be one of error, skip-broken (got 'skip')");
    EXPECT_EQ(job_error("scene: builtin:demo\ntextures: skip-brokn\n"),
              "/jobs/job.yaml:2:11: textures: must be one of error, skip-broken (got "
              "'skip-brokn'); did you mean 'skip-broken'?");
    // The dry run prints the key, and it parses back.
    const std::string yaml = job_to_yaml(skip);
    EXPECT_NE(yaml.find("textures: skip-broken\n"), std::string::npos) << yaml;
    EXPECT_EQ(parse_job(yaml, "/elsewhere/job.yaml").broken_textures, BrokenTextures::skip);
    EXPECT_NE(job_to_yaml(job_of(kDemo)).find("textures: error\n"), std::string::npos);
}

TEST(Job, SequenceOptionsCarryTheJobsChoices) {
    const Job job = job_of("scene: builtin:demo\nanimation: 2\nfps: 30\ncamera: {gltf: 1}\n");
    const SequenceOptions o = sequence_options(job);
    EXPECT_EQ(o.animation, "2");
    EXPECT_EQ(o.camera, 1);
    EXPECT_EQ(o.fps, 30.0);
    EXPECT_EQ(sequence_options(job_of("scene: builtin:demo\nanimation: walk\n")).animation, "walk");
    EXPECT_EQ(sequence_options(job_of("scene: builtin:demo\n")).animation, "");
}

TEST(Job, GltfSceneIsAnIndexOrANameAndUnsetMeansTheDefault) {
    EXPECT_EQ(job_of("scene: builtin:demo\ngltf_scene: 3\n").gltf_scene_index, 3);
    EXPECT_EQ(job_of("scene: builtin:demo\ngltf_scene: Night\n").gltf_scene_name, "Night");
    // A quoted number is a name (find_gltf_scene still tries it as an index if no scene has it).
    EXPECT_EQ(job_of("scene: builtin:demo\ngltf_scene: \"2\"\n").gltf_scene_name, "2");
    // Scene 0 is not the default (a file's default scene may be another), so "0" reaches the
    // sequence, while no key leaves the choice to the file.
    EXPECT_EQ(sequence_options(job_of("scene: builtin:demo\ngltf_scene: 0\n")).scene, "0");
    EXPECT_EQ(sequence_options(job_of("scene: builtin:demo\ngltf_scene: Night\n")).scene, "Night");
    EXPECT_EQ(sequence_options(job_of(kDemo)).scene, "");
    EXPECT_EQ(sequence_options(job_of(kDemo, {"gltf_scene=2"})).scene, "2");
}

TEST(Job, GltfSceneErrorsNameFileLineAndKey) {
    EXPECT_EQ(job_error("scene: builtin:demo\ngltf_scene: -1\n"),
              "/jobs/job.yaml:2:13: gltf_scene: must be 0..1048576 (got -1)");
    EXPECT_EQ(job_error("scene: builtin:demo\ngltf_scene: [1]\n"),
              "/jobs/job.yaml:2:13: gltf_scene: expected a non-empty string, got a list");
    EXPECT_EQ(job_error("scene: builtin:demo\ngltf_scene: \"\"\n"),
              "/jobs/job.yaml:2:13: gltf_scene: expected a non-empty string, got the quoted "
              "string \"\"");
    EXPECT_EQ(job_error("scene: builtin:demo\ngltf_scen: 1\n"),
              "/jobs/job.yaml:2:1: gltf_scen: unknown key 'gltf_scen' (did you mean "
              "'gltf_scene'?)");
    EXPECT_EQ(job_error(kDemo, {"gltf_scene=-2"}),
              "--set gltf_scene=-2: gltf_scene: must be 0..1048576 (got -2)");
}

TEST(Job, ResolvedYamlKeepsTheGltfSceneOnlyWhenSet) {
    EXPECT_EQ(job_to_yaml(job_of(kDemo)).find("gltf_scene"), std::string::npos);
    for (const char* value : {"1", "Night"}) {
        const Job a = job_of(std::string(kDemo) + "gltf_scene: " + value + "\n");
        const std::string yaml = job_to_yaml(a);
        EXPECT_NE(yaml.find(std::string("gltf_scene: ") + value + "\n"), std::string::npos) << yaml;
        const Job b = parse_job(yaml, "/elsewhere/job.yaml");
        EXPECT_EQ(b.gltf_scene_index, a.gltf_scene_index) << value;
        EXPECT_EQ(b.gltf_scene_name, a.gltf_scene_name) << value;
        EXPECT_EQ(job_to_yaml(b), yaml);
    }
}

}  // namespace
}  // namespace reel
