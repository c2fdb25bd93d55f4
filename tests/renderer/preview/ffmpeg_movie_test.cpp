// movie.mp4 and movie.gif through ffmpeg: one video frame per rendered frame at the job's rate,
// odd sizes, and what a missing or failing ffmpeg leaves (nothing new, the frames untouched).

#include "renderer/preview/ffmpeg_movie.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/renderer/preview/preview_fixtures.h"
#include "tests/support/error_text.h"
#include "tests/support/movie_probe.h"
#include "tests/support/scoped_env.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

bool contains(const std::vector<std::string>& args, const std::string& word) {
    return std::find(args.begin(), args.end(), word) != args.end();
}

TEST(FfmpegMovieArguments, OddSizesArePaddedForTheMp4Only) {
    const auto odd = ffmpeg_movie_arguments(MovieFormat::mp4, "in/%06d.png", 33, 19, 24, "o");
    EXPECT_TRUE(contains(odd,
                         "pad=34:20:0:0,fillborders=right=1:bottom=1:mode=smear,"
                         "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p"));
    EXPECT_TRUE(contains(odd, "libx264"));
    EXPECT_TRUE(contains(odd, "yuv420p"));
    const auto even = ffmpeg_movie_arguments(MovieFormat::mp4, "in/%06d.png", 32, 18, 24, "o");
    EXPECT_TRUE(contains(even, "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p"));
    const auto gif = ffmpeg_movie_arguments(MovieFormat::gif, "in/%06d.png", 33, 19, 23.976, "o");
    EXPECT_TRUE(contains(gif, "23.976"));
    EXPECT_FALSE(contains(gif, "libx264"));
    // The output comes last, after its format: a temporary name has no telling extension.
    EXPECT_EQ(std::vector<std::string>(gif.end() - 3, gif.end()),
              (std::vector<std::string>{"-f", "gif", "o"}));
}

// Frames with gaps in their numbers, at an odd size: the movie has one frame for each.
class FfmpegMovie : public ::testing::Test {
  protected:
    void SetUp() override {
        test::write_frames(dir_.path().string(), {0, 1, 2, 4, 5, 9}, 33, 19, 12, true);
        frames_ = find_frame_files(dir_.path().string(), "frame_%04d.exr");
    }
    ScratchDir dir_;
    std::vector<FrameFile> frames_;
};

TEST_F(FfmpegMovie, Mp4HasOneFramePerRenderedFrameAtTheRate) {
    write_movie(MovieFormat::mp4, frames_, 12, dir_ / "movie.mp4");
    const auto probe = test::probe_movie(dir_ / "movie.mp4");
    EXPECT_EQ(probe.at("codec_name"), "h264");
    EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
    EXPECT_EQ(probe.at("nb_read_frames"), "6");
    EXPECT_EQ(probe.at("r_frame_rate"), "12/1");
    EXPECT_EQ(probe.at("width"), "34");  // 33 x 19 padded to even
    EXPECT_EQ(probe.at("height"), "20");
    // Nothing else is left beside it: no temporary file, no folder of links.
    const auto names = dir_.list();
    EXPECT_EQ(
        std::count_if(names.begin(), names.end(),
                      [](const std::string& n) { return n.find("tmp") != std::string::npos; }),
        0);
}

TEST_F(FfmpegMovie, GifHasOneFramePerRenderedFrame) {
    write_movie(MovieFormat::gif, frames_, 12, dir_ / "movie.gif");
    const auto probe = test::probe_movie(dir_ / "movie.gif");
    EXPECT_EQ(probe.at("codec_name"), "gif");
    EXPECT_EQ(probe.at("nb_read_frames"), "6");
    EXPECT_EQ(probe.at("width"), "33");  // a GIF takes any size
    EXPECT_EQ(probe.at("height"), "19");
}

TEST_F(FfmpegMovie, MissingFfmpegIsOneLineNamingThePackageAndTouchesNothing) {
    const auto before = test::file_hashes(dir_.path());
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    EXPECT_EQ(
        test::error_text([&] { write_movie(MovieFormat::mp4, frames_, 12, dir_ / "movie.mp4"); }),
        "ffmpeg not found on PATH: install the Debian package ffmpeg");
    EXPECT_EQ(test::file_hashes(dir_.path()), before);
}

TEST_F(FfmpegMovie, FailingFfmpegLeavesNoHalfMovieAndKeepsTheOldOne) {
    dir_.write("movie.mp4", "the movie of an earlier run");
    const auto before = test::file_hashes(dir_.path());
    // An ffmpeg that writes half a file to its output (the last argument) and fails.
    const ScratchDir bin("fake_ffmpeg");
    bin.write("ffmpeg",
              "#!/bin/sh\nfor a; do last=$a; done\necho half > \"$last\"\n"
              "echo 'Conversion failed: simulated' >&2\nexit 1\n");
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const test::ScopedEnv path("PATH", bin.path().string());
    EXPECT_EQ(
        test::error_text([&] { write_movie(MovieFormat::mp4, frames_, 12, dir_ / "movie.mp4"); }),
        dir_ / "movie.mp4" + ": ffmpeg failed (exit 1): Conversion failed: simulated");
    EXPECT_EQ(test::file_hashes(dir_.path()), before);
}

TEST_F(FfmpegMovie, APreviewOfAnotherSizeIsAnErrorNamingIt) {
    write_png_preview(frames_[3].png, test::frame_image(4, 32, 19));
    EXPECT_EQ(
        test::error_text([&] { write_movie(MovieFormat::mp4, frames_, 12, dir_ / "movie.mp4"); }),
        frames_[3].png + ": is 32x19, the first frame 33x19: the frames of a movie share one size");
    EXPECT_FALSE(fs::exists(dir_ / "movie.mp4"));
}

}  // namespace
}  // namespace reel
