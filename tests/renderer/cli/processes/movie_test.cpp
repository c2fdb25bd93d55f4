// output.movie and `reel preview` as a user or a farm runs them: the movie comes after every
// frame and stats.csv are on disk; a missing ffmpeg is found before the first frame; a failing
// one after a complete render exits 3 and keeps everything; `reel preview` on a finished render
// made without previews; `reel stats plot` of a render's stats.csv. Each test renders a few tiny
// frames of the demo clip.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/support/demo_job.h"
#include "tests/support/movie_probe.h"
#include "tests/support/reel_process.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr int kFrames = 4;

// A job of kFrames frames at an odd size into dir/out, with `output` keys added.
std::string write_job(const ScratchDir& dir, const std::string& output) {
    std::string yaml = test::demo_job_yaml(kFrames, 33, 19, 1, "out");
    yaml.replace(yaml.find("output: {dir: out}"), 18, "output: {dir: out, " + output + "}");
    test::write_text(dir / "job.yaml", yaml);
    return dir / "job.yaml";
}

// The names in `dir` that are neither frames nor stats.csv.
std::vector<std::string> other_files(const ScratchDir& dir, const std::string& folder) {
    std::vector<std::string> names;
    for (const std::string& n : dir.list(dir / folder))
        if (!std::regex_match(n, std::regex("frame_\\d{4}\\.(exr|png)|stats\\.csv(\\.lock)?")))
            names.push_back(n);
    return names;
}

TEST(Movie, RenderMakesItAfterTheFramesAndTheCsv) {
    ScratchDir dir;
    const std::string job = write_job(dir, "movie: {gif: true}");
    ASSERT_EQ(test::run_reel({"render", job}, dir / "out.txt", dir / "err.txt"), 0)
        << test::read_text(dir / "err.txt");
    const std::string log = test::read_text(dir / "out.txt");
    const std::string out = dir / "out";
    // The summary of the frames first, then the movie step's lines.
    EXPECT_TRUE(std::regex_search(log, std::regex("\nrendered 4 of 4 frames [^\n]*\n(  [^\n]*\n)*"
                                                  "making contact sheet " +
                                                  out +
                                                  "/contact_sheet.png \\.\\.\\.\n"
                                                  "wrote " +
                                                  out +
                                                  "/contact_sheet.png: 4 of 4 frames in 2x2\n"
                                                  "making movie " +
                                                  out +
                                                  "/movie.mp4 \\.\\.\\.\n"
                                                  "wrote " +
                                                  out +
                                                  "/movie.mp4: 4 frames at 24 fps\n"
                                                  "making movie " +
                                                  out +
                                                  "/movie.gif \\.\\.\\.\n"
                                                  "wrote " +
                                                  out + "/movie.gif: 4 frames at 24 fps\n$")))
        << log;
    EXPECT_EQ(other_files(dir, "out"), (std::vector<std::string>{"contact_sheet.png", "movie.gif",
                                                                 "movie.lock", "movie.mp4"}));
    const auto mp4 = test::probe_movie(out + "/movie.mp4");
    EXPECT_EQ(mp4.at("nb_read_frames"), "4");
    EXPECT_EQ(mp4.at("r_frame_rate"), "24/1");
    EXPECT_EQ(mp4.at("width"), "34");
    EXPECT_EQ(test::probe_movie(out + "/movie.gif").at("nb_read_frames"), "4");
    // The previews the movie is made of were written although output.preview is off.
    EXPECT_TRUE(fs::exists(out + "/frame_0003.png"));
    EXPECT_EQ(test::csv_frames(out + "/stats.csv"), (std::vector<int>{0, 1, 2, 3}));
}

TEST(Movie, MissingFfmpegFailsBeforeTheFirstFrame) {
    ScratchDir dir;
    const std::string job = write_job(dir, "movie: true");
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    EXPECT_EQ(test::run_reel({"render", job}, dir / "out.txt", dir / "err.txt"), 1);
    EXPECT_EQ(test::read_text(dir / "err.txt"),
              "error: ffmpeg not found on PATH: install the Debian package ffmpeg\n");
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Movie, FailingFfmpegAfterACompleteRenderExits3AndKeepsEverything) {
    ScratchDir dir;
    const std::string job = write_job(dir, "movie: {contact_sheet: false}");
    {
        // An ffmpeg that fails, first on PATH.
        const ScratchDir bin("fake_ffmpeg");
        bin.write("ffmpeg", "#!/bin/sh\necho 'Conversion failed: simulated' >&2\nexit 1\n");
        fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
        const test::ScopedEnv path("PATH", bin.path().string() + ":" + std::getenv("PATH"));
        EXPECT_EQ(test::run_reel({"render", job}, dir / "out.txt", dir / "err.txt"), 3);
    }
    const std::string out = dir / "out";
    EXPECT_EQ(test::read_text(dir / "err.txt"),
              "error: " + out +
                  "/movie.mp4: ffmpeg failed (exit 1): Conversion failed: "
                  "simulated; the 4 frames and stats.csv are complete (make the movie again with: "
                  "reel preview " +
                  out + ")\n");
    EXPECT_EQ(test::csv_frames(out + "/stats.csv"), (std::vector<int>{0, 1, 2, 3}));
    // 4 EXRs, 4 previews, stats.csv and the locks of stats.csv and the movie step
    EXPECT_EQ(dir.list(dir / "out").size(), 11u);
    EXPECT_EQ(other_files(dir, "out"), std::vector<std::string>{"movie.lock"});

    // With the real ffmpeg, `reel preview` makes the movie from what the render left, reading
    // the frame rate from the frames.
    const auto frames = test::file_hashes(out);
    ASSERT_EQ(test::run_reel({"preview", out, "--mp4"}, dir / "out.txt", dir / "err.txt"), 0)
        << test::read_text(dir / "err.txt");
    EXPECT_EQ(test::probe_movie(out + "/movie.mp4").at("nb_read_frames"), "4");
    for (const auto& [name, hash] : frames) EXPECT_EQ(test::file_hashes(out).at(name), hash);
}

TEST(Movie, PreviewOfARenderWithoutPreviews) {
    ScratchDir dir;
    const std::string job = write_job(dir, "preview: false");
    ASSERT_EQ(test::run_reel({"render", job, "--quiet", "--set", "fps=12"}, dir / "out.txt",
                             dir / "err.txt"),
              0)
        << test::read_text(dir / "err.txt");
    const std::string out = dir / "out";
    EXPECT_FALSE(fs::exists(out + "/frame_0000.png"));
    const auto exrs = test::file_hashes(out);
    ASSERT_EQ(
        test::run_reel({"preview", out, "-o", dir / "review"}, dir / "out.txt", dir / "err.txt"), 0)
        << test::read_text(dir / "err.txt");
    EXPECT_EQ(test::read_text(dir / "out.txt").substr(0, 41),
              "making 4 PNG previews from the EXRs ...\nm");
    EXPECT_EQ(dir.list(dir / "review"),
              (std::vector<std::string>{"contact_sheet.png", "movie.mp4"}));
    EXPECT_EQ(test::probe_movie(dir / "review/movie.mp4").at("r_frame_rate"), "12/1");
    // The EXRs are as they were; the previews are new files beside them.
    for (const auto& [name, hash] : exrs) EXPECT_EQ(test::file_hashes(out).at(name), hash);
    EXPECT_TRUE(fs::exists(out + "/frame_0003.png"));
}

TEST(StatsPlotCommand, DrawsARendersStatsCsv) {
    ScratchDir dir;
    const std::string job = write_job(dir, "stats: build.csv");
    ASSERT_EQ(test::run_reel({"render", job, "--quiet"}, dir / "out.txt", dir / "err.txt"), 0)
        << test::read_text(dir / "err.txt");
    ASSERT_EQ(test::run_reel({"stats", "plot", dir / "out", "--stats", "build.csv"},
                             dir / "out.txt", dir / "err.txt"),
              0)
        << test::read_text(dir / "err.txt");
    EXPECT_EQ(test::read_text(dir / "out.txt"),
              "wrote " + dir / "out/build.png" + ": 4 frames of " + dir / "out/build.csv" + "\n");
    EXPECT_EQ(test::read_text(dir / "out/build.png").substr(1, 3), "PNG");
    // -o names the PNG anywhere.
    ASSERT_EQ(test::run_reel({"stats", "plot", dir / "out", "--stats", "build.csv", "-o",
                              dir / "elsewhere.png"},
                             dir / "out.txt", dir / "err.txt"),
              0);
    EXPECT_TRUE(fs::exists(dir / "elsewhere.png"));
}

TEST(Movie, AShardMakesNoMovie) {
    ScratchDir dir;
    const std::string job = write_job(dir, "movie: true");
    ASSERT_EQ(test::run_reel({"render", job, "--shard", "0/2"}, dir / "out.txt", dir / "err.txt"),
              0)
        << test::read_text(dir / "err.txt");
    EXPECT_NE(test::read_text(dir / "out.txt")
                  .find("output.movie: not made by a shard; run `reel preview " + dir / "out" +
                        "` once every shard is done\n"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "out/movie.mp4"));
    EXPECT_FALSE(fs::exists(dir / "out/contact_sheet.png"));
}

}  // namespace
}  // namespace reel
