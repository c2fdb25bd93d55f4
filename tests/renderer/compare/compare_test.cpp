// renderer/compare/: the measures on images built here pixel by pixel, the thresholds'
// verdict, frame files found by number, two folders compared frame by frame (one side only,
// difference images, table and JSON). No device: nothing renders.

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "renderer/compare/comparison.h"
#include "renderer/compare/difference_image.h"
#include "renderer/compare/frame_files.h"
#include "renderer/compare/image_difference.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::error_text;
using test::ScratchDir;

// A width x height RGBA image of one grey.
OIIO::ImageBuf flat(int width, int height, float grey) {
    OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
    const float colour[4] = {grey, grey, grey, 1.0f};
    OIIO::ImageBufAlgo::fill(image, colour);
    return image;
}

// `image` with channel `c` of pixel (x, y) set to `value`.
OIIO::ImageBuf with_sample(OIIO::ImageBuf image, int x, int y, int c, float value) {
    float pixel[4];
    image.getpixel(x, y, pixel, 4);
    pixel[c] = value;
    image.setpixel(x, y, pixel, 4);
    return image;
}

void write(const OIIO::ImageBuf& image, const std::string& path) {
    ASSERT_TRUE(image.write(path, OIIO::TypeDesc::FLOAT)) << image.geterror();
}

TEST(ImageDifference, IdenticalImagesMeasureZero) {
    const ImageDifference d = measure_difference(flat(8, 4, 0.5f), flat(8, 4, 0.5f), 1e-6);
    EXPECT_TRUE(d.mismatch.empty());
    EXPECT_EQ(d.pixels(), 32u);
    EXPECT_EQ(d.rmse, 0.0);
    EXPECT_EQ(d.max_abs, 0.0);
    EXPECT_EQ(d.pixels_over, 0u);
    EXPECT_TRUE(std::isinf(d.psnr));
    EXPECT_TRUE(threshold_failures(d, CompareThresholds{}).empty());
}

TEST(ImageDifference, OneSampleOffIsMeasuredWhereItIs) {
    // 4x4 RGBA: one of 64 samples off by 0.5, so rmse = sqrt(0.25 / 64) = 0.0625.
    const ImageDifference d =
        measure_difference(with_sample(flat(4, 4, 0.25f), 3, 1, 2, 0.75f), flat(4, 4, 0.25f), 0.01);
    EXPECT_DOUBLE_EQ(d.max_abs, 0.5);
    EXPECT_EQ(d.max_x, 3);
    EXPECT_EQ(d.max_y, 1);
    EXPECT_NEAR(d.rmse, 0.0625, 1e-9);
    EXPECT_NEAR(d.psnr, 20.0 * std::log10(16.0), 1e-6);
    EXPECT_EQ(d.pixels_over, 1u);
    EXPECT_DOUBLE_EQ(d.fraction_over(), 1.0 / 16.0);
}

TEST(ImageDifference, EachThresholdFailsOnItsOwn) {
    const ImageDifference d =
        measure_difference(with_sample(flat(4, 4, 0.25f), 0, 0, 0, 0.75f), flat(4, 4, 0.25f), 0.01);
    CompareThresholds loose;
    loose.pixel_threshold = 0.01;
    loose.max_pixel_fraction = 1.0 / 16.0;
    EXPECT_TRUE(threshold_failures(d, loose).empty());

    CompareThresholds t = loose;
    t.max_pixel_fraction = 0.05;
    ASSERT_EQ(threshold_failures(d, t).size(), 1u);
    EXPECT_NE(threshold_failures(d, t)[0].find("of the pixels over 0.01"), std::string::npos);
    t = loose;
    t.max_abs = 0.4;
    ASSERT_EQ(threshold_failures(d, t).size(), 1u);
    EXPECT_NE(threshold_failures(d, t)[0].find("max difference 0.5 > 0.4"), std::string::npos);
    t = loose;
    t.max_rmse = 0.06;
    ASSERT_EQ(threshold_failures(d, t).size(), 1u);
    EXPECT_NE(threshold_failures(d, t)[0].find("rmse 0.0625 > 0.06"), std::string::npos);
    t = loose;
    t.min_psnr = 25;
    ASSERT_EQ(threshold_failures(d, t).size(), 1u);
    EXPECT_NE(threshold_failures(d, t)[0].find("psnr 24.08 dB < 25 dB"), std::string::npos);
    // The defaults (idiff's) fail any difference.
    EXPECT_EQ(threshold_failures(d, CompareThresholds{}).size(), 1u);
}

TEST(ImageDifference, NonFiniteSamplesAreCountedNotAveraged) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const OIIO::ImageBuf a = with_sample(with_sample(flat(4, 4, 0.5f), 1, 1, 0, nan), 2, 2, 1, inf);
    // A pixel threshold of 1: only the NaN/Inf limit can fail.
    const ImageDifference d = measure_difference(a, flat(4, 4, 0.5f), 1.0);
    EXPECT_EQ(d.nonfinite_a.nan, 1u);
    EXPECT_EQ(d.nonfinite_a.inf, 1u);
    EXPECT_EQ(d.nonfinite_b.total(), 0u);
    EXPECT_TRUE(std::isfinite(d.rmse));
    EXPECT_TRUE(std::isfinite(d.max_abs));
    CompareThresholds t;
    t.pixel_threshold = 1.0;
    const auto failures = threshold_failures(d, t);
    ASSERT_EQ(failures.size(), 1u) << difference_summary(d);
    EXPECT_EQ(failures[0], "A has 1 NaN and 1 Inf samples (allowed 0)");
    t.max_nonfinite = 2;
    EXPECT_TRUE(threshold_failures(d, t).empty());
}

// On rendered frames: Yee's metric models masking and adaptation, and finds nothing in
// synthetic flat images (measured: a 0.2/0.8 checker against flat 0.2 gives 0 pixels).
TEST(ImageDifference, YeesMetricIsMeasuredOnlyWhenJudged) {
    const std::string wave = std::string(REEL_SOURCE_DIR) + "/tests/golden/images/wave/";
    const OIIO::ImageBuf first = read_float_image(wave + "frame_0000.exr");
    const OIIO::ImageBuf later = read_float_image(wave + "frame_0012.exr");
    CompareThresholds t;
    EXPECT_FALSE(measure_difference(first, later, t).perceptual_pixels.has_value());
    t.max_perceptual_fraction = 0.01;
    EXPECT_EQ(measure_difference(first, first, t).perceptual_pixels, 0u);
    const ImageDifference d = measure_difference(first, later, t);
    ASSERT_TRUE(d.perceptual_pixels.has_value());
    EXPECT_GT(*d.perceptual_pixels, 0u);
    EXPECT_LT(*d.perceptual_pixels, d.pixels_over);  // fewer than a numeric bar finds
    t.pixel_threshold = 1e6;                         // nothing but the perceptual limit can fail
    const auto failures = threshold_failures(measure_difference(first, later, t), t);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_NE(failures[0].find("perceptibly different (Yee) > 1%"), std::string::npos)
        << failures[0];
}

TEST(ImageDifference, OtherSizesAreAMismatchNotAMeasure) {
    const ImageDifference d = measure_difference(flat(4, 4, 0), flat(4, 2, 0), 0.01);
    EXPECT_EQ(d.mismatch, "size differs: 4x4x4 vs 4x2x4");
    EXPECT_EQ(threshold_failures(d, CompareThresholds{}),
              std::vector<std::string>{"size differs: 4x4x4 vs 4x2x4"});
}

TEST(ImageDifference, WithOverridesReplacesOnlyWhatIsGiven) {
    CompareThresholds base;
    base.max_abs = 0.1;
    ThresholdOverrides o;
    o.max_rmse = 0.5;
    o.pixel_threshold = 0.02;
    const CompareThresholds t = with_overrides(base, o);
    EXPECT_EQ(t.max_abs, 0.1);
    EXPECT_EQ(t.max_rmse, 0.5);
    EXPECT_EQ(t.pixel_threshold, 0.02);
    EXPECT_EQ(t.max_pixel_fraction, base.max_pixel_fraction);
}

TEST(FrameFiles, TheNumberIsTheDigitsBeforeExr) {
    int f = -1;
    EXPECT_TRUE(frame_number_of("frame_0012.exr", f));
    EXPECT_EQ(f, 12);
    EXPECT_TRUE(frame_number_of("shot.7.exr", f));
    EXPECT_EQ(f, 7);
    EXPECT_TRUE(frame_number_of("take-12.exr", f));
    EXPECT_EQ(f, 12);
    EXPECT_FALSE(frame_number_of("beauty.exr", f));
    EXPECT_FALSE(frame_number_of("frame_0012.png", f));
    EXPECT_FALSE(frame_number_of("frame_0012.exr.tmp-41", f));
    EXPECT_FALSE(frame_number_of("frame_12345678901.exr", f));
}

TEST(FrameFiles, AFolderIsReadByNumber) {
    ScratchDir dir;
    for (const char* name :
         {"frame_0002.exr", "frame_0010.exr", "frame_0003.exr.tmp-77", "stats.csv", "beauty.exr"})
        dir.write(name, "");
    const FrameFiles frames = frames_in_folder(dir.path().string());
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(fs::path(frames.at(2)).filename(), "frame_0002.exr");
    EXPECT_EQ(fs::path(frames.at(10)).filename(), "frame_0010.exr");
}

TEST(FrameFiles, TwoSequencesInOneFolderNeedThePattern) {
    ScratchDir dir;
    dir.write("beauty_0001.exr", "");
    dir.write("depth_0001.exr", "");
    EXPECT_NE(error_text([&] {
                  frames_in_folder(dir.path().string());
              }).find("are both frame 1; give the frame pattern"),
              std::string::npos);
    const FrameFiles beauty = frames_in_folder(dir.path().string(), "beauty_%04d.exr");
    ASSERT_EQ(beauty.size(), 1u);
    EXPECT_EQ(fs::path(beauty.at(1)).filename(), "beauty_0001.exr");
}

// A pattern with text after its %d: the number is read where the pattern puts it, and every
// frame is found, not only the ones whose digits happen to end the name.
TEST(FrameFiles, APatternReadsTheNumberWhereItPutsIt) {
    ScratchDir dir;
    for (const char* name : {"shot_0001_v2.exr", "shot_0002_v2.exr", "shot_0010_v2.exr",
                             "shot_12_v2.exr", "shot_0003_v3.exr", "take_0004_v2.exr"})
        dir.write(name, "");
    const FrameFiles frames = frames_in_folder(dir.path().string(), "shot_%04d_v2.exr");
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(fs::path(frames.at(1)).filename(), "shot_0001_v2.exr");
    EXPECT_EQ(fs::path(frames.at(2)).filename(), "shot_0002_v2.exr");
    EXPECT_EQ(fs::path(frames.at(10)).filename(), "shot_0010_v2.exr");
    const FrameFiles percent =
        frames_in_folder((dir.write("f_0007_50%.exr", ""), dir.path().string()), "f_%04d_50%%.exr");
    ASSERT_EQ(percent.size(), 1u);
    EXPECT_EQ(percent.begin()->first, 7);
}

TEST(FrameFiles, UpperCaseExrIsAFrameToo) {
    int f = -1;
    EXPECT_TRUE(frame_number_of("FRAME_0005.EXR", f));
    EXPECT_EQ(f, 5);
}

TEST(FrameFiles, NoFramesOrNoFolderIsAnError) {
    ScratchDir dir;
    dir.write("stats.csv", "");
    EXPECT_EQ(error_text([&] { frames_in_folder(dir.path().string()); }),
              dir.path().string() + ": no EXR frames in the folder (no *NNNN.exr files)");
    EXPECT_EQ(error_text([&] { frames_in_folder(dir / "missing"); }),
              dir / "missing" + ": not a folder");
    EXPECT_NE(error_text([&] {
                  frames_in_folder(dir.path().string(), "frame_%s.exr");
              }).find("only %d conversions"),
              std::string::npos);
}

// Two folders: frames 0-2 in A, 1-3 in B, frame 2 differs.
class TwoFolders : public ::testing::Test {
  protected:
    void SetUp() override {
        fs::create_directories(a_);
        fs::create_directories(b_);
        for (int f = 0; f <= 2; ++f)
            write(flat(4, 4, 0.5f), a_ + "/frame_000" + std::to_string(f) + ".exr");
        for (int f = 1; f <= 3; ++f)
            write(f == 2 ? with_sample(flat(4, 4, 0.5f), 1, 2, 0, 0.9f) : flat(4, 4, 0.5f),
                  b_ + "/frame_000" + std::to_string(f) + ".exr");
    }
    ScratchDir dir_;
    std::string a_ = dir_ / "a", b_ = dir_ / "b";
};

TEST_F(TwoFolders, FramesAreMatchedByNumber) {
    CompareOptions options;
    options.diff_dir = dir_ / "diff";
    const Comparison c = compare_renders(a_, b_, options);
    ASSERT_EQ(c.frames.size(), 2u);
    EXPECT_EQ(c.frames[0].frame, 1);
    EXPECT_TRUE(c.frames[0].failures.empty());
    EXPECT_EQ(c.frames[1].frame, 2);
    EXPECT_FALSE(c.frames[1].failures.empty());
    EXPECT_EQ(c.failing_frames(), std::vector<int>{2});
    ASSERT_EQ(c.only_in_a.size(), 1u);
    EXPECT_EQ(c.only_in_a.begin()->first, 0);
    ASSERT_EQ(c.only_in_b.size(), 1u);
    EXPECT_EQ(c.only_in_b.begin()->first, 3);
    EXPECT_FALSE(c.passed());
    EXPECT_EQ(dir_.list(dir_ / "diff"),
              (std::vector<std::string>{"frame_0001.diff.png", "frame_0002.diff.png"}));
    EXPECT_NEAR(c.frames[1].difference_scale, 0.4, 1e-6);

    const std::string table = comparison_table(c);
    EXPECT_NE(table.find("frame 0 only in " + a_), std::string::npos) << table;
    EXPECT_NE(table.find("frame 3 only in " + b_), std::string::npos) << table;
    EXPECT_NE(table.find("DIFFERENT: 1 of 2 compared frames over the thresholds (2), 2 on one "
                         "side only"),
              std::string::npos)
        << table;

    const nlohmann::json json = comparison_json(c);
    EXPECT_FALSE(json["passed"].get<bool>());
    EXPECT_TRUE(json["frames"][0]["psnr_db"].is_null());  // identical: an infinite PSNR
    EXPECT_EQ(json["frames"][1]["pixels_over"].get<int>(), 1);
    EXPECT_EQ(json["only_in_b"][0]["frame"].get<int>(), 3);
    EXPECT_TRUE(json["thresholds"]["max_rmse"].is_null());
}

TEST_F(TwoFolders, TheSameFramesPass) {
    const Comparison c = compare_renders(a_, a_, CompareOptions{});
    EXPECT_TRUE(c.passed());
    EXPECT_NE(comparison_table(c).find("same: 3 frames within the thresholds"), std::string::npos);
}

// A truncated frame in a folder fails that frame with the reader's error; the others are
// still compared.
TEST_F(TwoFolders, AnUnreadableFrameFailsAloneInAFolder) {
    test::write_text(b_ + "/frame_0001.exr", "truncated");
    const Comparison c = compare_renders(a_, b_, CompareOptions{});
    ASSERT_EQ(c.frames.size(), 2u);
    ASSERT_EQ(c.frames[0].failures.size(), 1u);
    EXPECT_NE(c.frames[0].failures[0].find(b_ + "/frame_0001.exr: cannot read image"),
              std::string::npos)
        << c.frames[0].failures[0];
    EXPECT_EQ(c.frames[1].frame, 2);
    EXPECT_TRUE(c.frames[1].difference.mismatch.empty());  // measured
    EXPECT_EQ(c.failing_frames(), (std::vector<int>{1, 2}));
    EXPECT_NE(comparison_table(c).find("FAIL: " + b_ + "/frame_0001.exr: cannot read image"),
              std::string::npos);
}

TEST_F(TwoFolders, TwoFilesPairWhateverTheirNumbers) {
    const Comparison c =
        compare_renders(a_ + "/frame_0001.exr", b_ + "/frame_0002.exr", CompareOptions{});
    ASSERT_EQ(c.frames.size(), 1u);
    EXPECT_EQ(c.frames[0].frame, 1);
    EXPECT_FALSE(c.passed());
}

TEST_F(TwoFolders, BadSidesAreErrorsNamingThem) {
    EXPECT_EQ(error_text([&] { compare_renders(a_, dir_ / "none", {}); }),
              dir_ / "none" + ": no such file or folder");
    EXPECT_EQ(error_text([&] { compare_renders(a_, b_ + "/frame_0001.exr", {}); }),
              b_ + "/frame_0001.exr: is a file but " + a_ +
                  " is a folder; compare two files or two folders");
    const std::string text = dir_.write("notes.txt", "not an image");
    EXPECT_NE(error_text([&] {
                  compare_renders(text, a_ + "/frame_0001.exr", {});
              }).find(text + ": cannot read image"),
              std::string::npos);
}

TEST(DifferenceImage, ShowsTheDifferenceAndNothingElse) {
    ScratchDir dir;
    const std::string path = dir / "d.png";
    const double scale = write_difference_image(with_sample(flat(4, 4, 0.5f), 2, 3, 1, 0.75f),
                                                flat(4, 4, 0.5f), path, 0);
    EXPECT_DOUBLE_EQ(scale, 0.25);
    const OIIO::ImageBuf picture = read_float_image(path);
    EXPECT_EQ(picture.spec().width, 4);
    EXPECT_EQ(picture.spec().nchannels, 3);
    float hot[3], cold[3];
    picture.getpixel(2, 3, hot, 3);
    picture.getpixel(0, 0, cold, 3);
    EXPECT_GT(hot[0] + hot[1] + hot[2], 2.0f);                 // the top of inferno: pale yellow
    EXPECT_LT(cold[0] + cold[1] + cold[2], 0.05f);             // its bottom: black
    EXPECT_EQ(dir.list(), std::vector<std::string>{"d.png"});  // no temporary left
}

}  // namespace
}  // namespace reel
