// The movie step as reel render and reel preview run it: previews first, then what was asked
// for, each reported; the EXRs only read; a missing tool found before any work.

#include "renderer/preview/movie_step.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/renderer/preview/preview_fixtures.h"
#include "tests/support/captured_file.h"
#include "tests/support/error_text.h"
#include "tests/support/movie_probe.h"
#include "tests/support/scoped_env.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Runs the step with its progress lines captured.
std::string run_step(const std::vector<FrameFile>& frames, const MovieStep& step) {
    const test::CapturedFile f;
    Progress progress(f.get(), false, false, 0);
    make_movie(frames, step, progress);
    return f.text();
}

TEST(MovieStep, MakesThePreviewsThenEverythingAskedForAndSaysSo) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 2, 4, 6, 8}, 16, 9, 24, false);
    const auto exrs = test::file_hashes(dir.path());
    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    const std::string out = dir / "movies";
    const std::string log = run_step(
        frames, MovieStep{MovieOutput{.mp4 = true, .gif = true, .contact_sheet = true}, 24.0, out});
    EXPECT_EQ(log,
              "making 5 PNG previews from the EXRs ...\n"
              "making contact sheet " +
                  out +
                  "/contact_sheet.png ...\n"
                  "wrote " +
                  out +
                  "/contact_sheet.png: 5 of 5 frames in 3x2\n"
                  "making movie " +
                  out +
                  "/movie.mp4 ...\n"
                  "wrote " +
                  out +
                  "/movie.mp4: 5 frames at 24 fps\n"
                  "making movie " +
                  out +
                  "/movie.gif ...\n"
                  "wrote " +
                  out + "/movie.gif: 5 frames at 24 fps\n");
    EXPECT_EQ(dir.list(fs::path(out)),
              (std::vector<std::string>{"contact_sheet.png", "movie.gif", "movie.mp4"}));
    EXPECT_EQ(test::probe_movie(out + "/movie.mp4").at("nb_read_frames"), "5");
    for (const auto& [name, hash] : exrs)
        EXPECT_EQ(test::file_hashes(dir.path()).at(name), hash) << name;
    // Run again: the previews are fresh now, and the files are replaced.
    const std::string again = run_step(
        frames, MovieStep{MovieOutput{.mp4 = false, .contact_sheet = true, .every = 2}, 24.0, out});
    EXPECT_EQ(again, "making contact sheet " + out +
                         "/contact_sheet.png ...\n"
                         "wrote " +
                         out + "/contact_sheet.png: 3 of 5 frames (every 2nd) in 2x2\n");
}

TEST(MovieStep, MissingFfmpegIsFoundBeforeAnyWork) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 1}, 16, 9, 24, false);
    const auto before = test::file_hashes(dir.path());
    const std::vector<FrameFile> frames = find_frame_files(dir.path().string(), "frame_%04d.exr");
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    EXPECT_EQ(test::error_text([&] {
                  run_step(frames, MovieStep{MovieOutput{}, 24.0, dir.path().string()});
              }),
              "ffmpeg not found on PATH: install the Debian package ffmpeg");
    // Not even the previews or the contact sheet were made.
    EXPECT_EQ(test::file_hashes(dir.path()), before);
    // A contact sheet alone needs no ffmpeg.
    run_step(frames, MovieStep{MovieOutput{.mp4 = false}, 24.0, dir.path().string()});
    EXPECT_TRUE(fs::exists(dir / "contact_sheet.png"));
}

}  // namespace
}  // namespace reel
