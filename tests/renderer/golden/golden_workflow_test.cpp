// renderer/golden/: `reel golden record` and `check` in process over a tiny demo clip rendered
// on the OpenCL device (PoCL here): the manifest, a passing check, a drifting one that names
// its frames and keeps its render, recorded overrides and thresholds, and the bad inputs.

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "renderer/golden/golden.h"
#include "renderer/util/version.h"
#include "tests/support/captured_file.h"
#include "tests/support/demo_job.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/tiny_gltf_writer.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::error_text;
using test::ScratchDir;

class GoldenWorkflow : public ::testing::Test {
  protected:
    // Four frames of the demo clip at 32x18, 1 spp: a few hundred ms in all.
    void SetUp() override { job_ = dir_.write("job.yaml", test::demo_job_yaml(4, 32, 18, 1)); }

    GoldenRecordResult record(const std::vector<std::string>& sets = {},
                              const std::string& frames = "", bool overwrite = false,
                              const ThresholdOverrides& thresholds = {}) {
        GoldenRecordOptions o;
        o.job = job_;
        o.dir = goldens_;
        o.sets = sets;
        o.frames = frames;
        o.overwrite = overwrite;
        o.thresholds = thresholds;
        o.quiet = true;
        return record_goldens(o);
    }

    GoldenCheckOptions check_options(const std::vector<std::string>& sets = {},
                                     const std::string& frames = "") {
        GoldenCheckOptions o;
        o.job = job_;
        o.dir = goldens_;
        o.sets = sets;
        o.frames = frames;
        o.out = dir_ / "check";
        o.quiet = true;
        return o;
    }

    ScratchDir dir_;
    std::string job_;
    std::string goldens_ = dir_ / "goldens";
};

TEST_F(GoldenWorkflow, RecordWritesFramesAndAManifest) {
    const GoldenRecordResult r = record({"image.spp=2"});
    EXPECT_EQ(r.manifest_path, goldens_ + "/golden.yaml");
    const GoldenManifest m = read_golden_manifest(r.manifest_path);
    EXPECT_EQ(m.reel_version, reel_version());
    EXPECT_EQ(m.job_hash, golden_job_hash(job_, {"image.spp=2"}));
    EXPECT_NE(m.job_hash, golden_job_hash(job_, {}));
    EXPECT_EQ(m.sets, std::vector<std::string>{"image.spp=2"});
    EXPECT_EQ(m.frame_list, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(m.frames.end, 3);
    EXPECT_EQ(m.pattern, "frame_%04d.exr");
    EXPECT_EQ(m.builder, "gpu");
    EXPECT_FALSE(m.device.empty());
    EXPECT_EQ(m.thresholds.max_abs, default_golden_thresholds().max_abs);
    EXPECT_EQ(m.thresholds.max_pixel_fraction, default_golden_thresholds().max_pixel_fraction);
    for (const char* f : {"frame_0000.exr", "frame_0003.exr"})
        EXPECT_TRUE(fs::exists(fs::path(goldens_) / f)) << f;
}

TEST_F(GoldenWorkflow, TheSameRenderPassesAndLeavesNothingBehind) {
    record();
    GoldenCheckOptions o = check_options();
    o.out.clear();  // a scratch folder of its own
    const GoldenCheckResult r = check_goldens(o);
    EXPECT_TRUE(r.comparison.passed()) << comparison_table(r.comparison);
    EXPECT_EQ(r.comparison.frames.size(), 4u);
    EXPECT_TRUE(r.notes.empty());
    EXPECT_FALSE(r.render_kept);
    EXPECT_FALSE(fs::exists(r.render_dir));
    for (const FrameComparison& f : r.comparison.frames) EXPECT_EQ(f.difference_image, "");
}

TEST_F(GoldenWorkflow, ADrawingChangeNamesTheFramesThatDrift) {
    record();
    const GoldenCheckResult r = check_goldens(check_options({"image.spp=4"}));
    EXPECT_FALSE(r.comparison.passed());
    EXPECT_EQ(r.comparison.failing_frames(), (std::vector<int>{0, 1, 2, 3}));
    EXPECT_TRUE(r.render_kept);
    EXPECT_TRUE(fs::exists(dir_ / "check/diff/frame_0002.diff.png"));
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("the job differs from the recorded one"), std::string::npos);
}

TEST_F(GoldenWorkflow, AnotherBuilderIsCheckedAgainstTheRecord) {
    record();
    const GoldenCheckResult r = check_goldens(check_options({"bvh.builder=sweep"}));
    EXPECT_TRUE(r.comparison.passed()) << comparison_table(r.comparison);
    ASSERT_EQ(r.notes.size(), 2u);
    EXPECT_EQ(r.notes[1], "recorded with the gpu builder, checked with sweep");
}

TEST_F(GoldenWorkflow, RecordedOverridesAndThresholdsApplyAgain) {
    ThresholdOverrides loose;
    loose.max_pixel_fraction = 1.0;
    loose.max_abs = 100.0;
    record({"image.width=24"}, "", false, loose);
    // Without the recorded image.width the sizes would differ; without the recorded thresholds
    // 4 spp against 1 spp would fail.
    const GoldenCheckResult r = check_goldens(check_options({"image.spp=4"}));
    EXPECT_TRUE(r.comparison.passed()) << comparison_table(r.comparison);
    EXPECT_EQ(r.comparison.frames.at(0).difference.width, 24);
}

TEST_F(GoldenWorkflow, FramesMustBeRecordedOnes) {
    record({}, "1-2");
    const GoldenCheckResult subset = check_goldens(check_options({}, "2-2"));
    EXPECT_TRUE(subset.comparison.passed());
    EXPECT_EQ(subset.comparison.frames.size(), 1u);

    GoldenCheckOptions o = check_options({}, "1-3");
    o.out = dir_ / "check2";
    EXPECT_EQ(
        error_text([&] { check_goldens(o); }),
        "--frames 1-3: frame 3 was not recorded in " + goldens_ + "/golden.yaml (recorded: 1, 2)");
    EXPECT_FALSE(fs::exists(dir_ / "check2"));  // refused before rendering
}

TEST_F(GoldenWorkflow, RecordingAgainNeedsOverwriteAndDropsOldFrames) {
    record();
    EXPECT_EQ(error_text([&] { record(); }),
              goldens_ +
                  ": holds goldens already (golden.yaml); pass --overwrite to record them "
                  "again");
    record({}, "0-1", true);
    EXPECT_EQ(dir_.list(goldens_), (std::vector<std::string>{"frame_0000.exr", "frame_0001.exr",
                                                             "golden.yaml", "stats.csv"}));
    EXPECT_EQ(read_golden_manifest(goldens_ + "/golden.yaml").frame_list, (std::vector<int>{0, 1}));
}

// A record that does not finish (here: stopped before its first frame, as by Ctrl-C) leaves
// the earlier goldens whole, manifest and frames, and no staging folder behind.
TEST_F(GoldenWorkflow, AnUnfinishedRecordKeepsTheEarlierOne) {
    record();
    const std::string before = test::read_text(goldens_ + "/golden.yaml");
    const std::string frame_before = test::read_text(goldens_ + "/frame_0002.exr");
    GoldenRecordOptions o;
    o.job = job_;
    o.dir = goldens_;
    o.sets = {"image.spp=4"};
    o.overwrite = true;
    o.quiet = true;
    const std::atomic<int> stop{SIGINT};
    o.stop = &stop;
    EXPECT_EQ(
        error_text([&] { record_goldens(o); }),
        "interrupted: nothing recorded; the earlier goldens in " + goldens_ + " are unchanged");
    EXPECT_EQ(test::read_text(goldens_ + "/golden.yaml"), before);
    EXPECT_EQ(test::read_text(goldens_ + "/frame_0002.exr"), frame_before);
    EXPECT_EQ(dir_.list(goldens_),
              (std::vector<std::string>{"frame_0000.exr", "frame_0001.exr", "frame_0002.exr",
                                        "frame_0003.exr", "golden.yaml", "stats.csv"}));
}

TEST_F(GoldenWorkflow, RecordingIntoAFolderOfOtherFilesNeedsOverwrite) {
    fs::create_directories(goldens_);
    dir_.write("goldens/notes.txt", "mine");
    EXPECT_EQ(error_text([&] { record(); }),
              goldens_ +
                  ": is not empty and holds no goldens (no golden.yaml); give an empty or "
                  "new folder, or pass --overwrite to record into it");
    EXPECT_EQ(test::read_text(goldens_ + "/notes.txt"), "mine");
}

TEST_F(GoldenWorkflow, BrokenGoldenFoldersAreOneLineErrors) {
    EXPECT_NE(error_text([&] {
                  check_goldens(check_options());
              }).find(goldens_ + "/golden.yaml: no golden manifest; record the goldens first"),
              std::string::npos);
    record();
    fs::remove(goldens_ + "/frame_0002.exr");
    EXPECT_EQ(error_text([&] { check_goldens(check_options()); }),
              goldens_ +
                  "/frame_0002.exr: golden frame 2 is listed in golden.yaml but missing; "
                  "record the goldens again");
    EXPECT_FALSE(fs::exists(dir_ / "check"));  // found before rendering

    const std::string manifest = goldens_ + "/golden.yaml";
    std::string text = test::read_text(manifest);
    text.replace(text.find("max_abs: 0.1"), 12, "max_abs: -3");
    test::write_text(manifest, text);
    EXPECT_NE(error_text([&] { read_golden_manifest(manifest); }).find(manifest + ":"),
              std::string::npos);
    EXPECT_NE(error_text([&] { read_golden_manifest(manifest); }).find("thresholds.max_abs"),
              std::string::npos);
}

// Hand-edited manifests: a missing limit is not "no limit", a frame list that disagrees with
// its range and a range beyond any job's are refused, each naming the file and key.
TEST_F(GoldenWorkflow, DamagedManifestsAreRefused) {
    record();
    const std::string manifest = goldens_ + "/golden.yaml";
    const std::string good = test::read_text(manifest);
    auto with = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        test::write_text(manifest, text);
        return error_text([&] { read_golden_manifest(manifest); });
    };
    EXPECT_NE(with("  max_abs: 0.1\n", "").find("thresholds.max_abs: missing (null: not checked)"),
              std::string::npos);
    EXPECT_NE(with("list: [0, 1, 2, 3]", "list: [0, 1, 3]")
                  .find("frames.list: does not match start 0, end 3, step 1"),
              std::string::npos);
    EXPECT_NE(with("end: 3", "end: 2147483647").find("frames.end"), std::string::npos);
}

TEST_F(GoldenWorkflow, TheCheckRendersOnlyIntoAnEmptyFolder) {
    record();
    fs::create_directories(dir_ / "check");
    dir_.write("check/keep.txt", "mine");
    EXPECT_EQ(error_text([&] { check_goldens(check_options()); }),
              dir_ / "check" +
                  ": is not empty; give an empty or new folder for the check's "
                  "render");
    EXPECT_EQ(test::read_text(dir_ / "check/keep.txt"), "mine");
}

// Goldens of a scene that lost a texture (textures: skip-broken) must say so, once, as
// `reel render` does: recorded silently, they would pin the wrong picture (issue 26).
TEST_F(GoldenWorkflow, RecordAndCheckPrintTheScenesWarningsOnce) {
    const std::string scene = test::write_textured_gltf(
        dir_, "corrupt", std::string(R"({"uri": ")") + test::kCorruptPngUri + "\"}");
    job_ = dir_.write("textured.yaml", "scene: " + scene +
                                           "\ntextures: skip-broken\nframes: {start: 0, end: 0}\n"
                                           "image: {width: 8, height: 8, spp: 1}\n");
    const std::string expected =
        "warning: " + scene + ": image 0 (data URI, image/png, 31 bytes) cannot be decoded (";
    auto expect_one_warning = [&](const std::string& text) {
        EXPECT_EQ(text.rfind(expected, 0), 0u) << text;
        EXPECT_EQ(text.find("warning:", 1), std::string::npos) << text;  // once, two materials
        EXPECT_EQ(text.back(), '\n') << text;
    };

    const test::CapturedFile recorded;
    GoldenRecordOptions r;
    r.job = job_;
    r.dir = goldens_;
    r.quiet = true;
    r.warnings = recorded.get();
    record_goldens(r);
    expect_one_warning(recorded.text());

    const test::CapturedFile checked;
    GoldenCheckOptions c = check_options();
    c.warnings = checked.get();
    EXPECT_TRUE(check_goldens(c).comparison.passed());
    expect_one_warning(checked.text());

    // Without skip-broken the record fails before rendering, naming the image.
    GoldenRecordOptions strict = r;
    strict.dir = dir_ / "strict";
    strict.sets = {"textures=error"};
    EXPECT_NE(error_text([&] {
                  record_goldens(strict);
              }).find(scene + ": image 0 (data URI, image/png, 31 bytes) cannot be decoded ("),
              std::string::npos);
}

}  // namespace
}  // namespace reel
