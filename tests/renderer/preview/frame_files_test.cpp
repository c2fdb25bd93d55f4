// The frames of an output folder: found by the job's pattern, in order, gaps allowed; the frame
// rate from the frames' own headers.

#include "renderer/preview/frame_files.h"

#include <gtest/gtest.h>

#include "tests/renderer/preview/preview_fixtures.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

using test::ScratchDir;

std::vector<int> numbers(const std::vector<FrameFile>& files) {
    std::vector<int> frames;
    for (const FrameFile& f : files) frames.push_back(f.frame);
    return frames;
}

TEST(FindFrameFiles, FramesOfThePatternInOrderWithGaps) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {12, 0, 5, 1}, 4, 2, 24, false);
    // Not frames of frame_%04d.exr: another width, a temporary file, a preview, another name.
    for (const char* name : {"frame_7.exr", "frame_0003.exr.tmp-42", "frame_0002.png", "x.exr"})
        dir.write(name, "");
    const std::vector<FrameFile> files = find_frame_files(dir.path().string(), "frame_%04d.exr");
    EXPECT_EQ(numbers(files), (std::vector<int>{0, 1, 5, 12}));
    EXPECT_EQ(files[2].exr, dir / "frame_0005.exr");
    EXPECT_EQ(files[2].png, dir / "frame_0005.png");
    // Another output.pattern finds its own frames only.
    dir.write("shot.9.exr", "");
    EXPECT_EQ(numbers(find_frame_files(dir.path().string(), "shot.%d.exr")), std::vector<int>{9});
}

TEST(FindFrameFiles, EmptyOrMissingFolderIsAnErrorNamingIt) {
    ScratchDir dir;
    EXPECT_EQ(test::error_text([&] { find_frame_files(dir.path().string(), "frame_%04d.exr"); }),
              dir.path().string() +
                  ": no frames named frame_%04d.exr (a render's output.dir; use --pattern for "
                  "another output.pattern)");
    EXPECT_EQ(test::error_text([&] { find_frame_files(dir / "missing", "frame_%04d.exr"); }),
              dir / "missing" + ": no such folder");
    EXPECT_NE(test::error_text([&] {
                  find_frame_files(dir.path().string(), "frame.exr");
              }).find("bad frame pattern"),
              std::string::npos);
}

TEST(JobFrameFiles, TheJobsFramesEachWithItsExr) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 2, 4}, 4, 2, 24, false);
    Job job;
    job.output.dir = dir.path().string();
    EXPECT_EQ(numbers(job_frame_files(job, {0, 2, 4})), (std::vector<int>{0, 2, 4}));
    EXPECT_EQ(test::error_text([&] {
                  job_frame_files(job, {0, 1, 2});
              }),
              dir / "frame_0001.exr" + ": the frame is missing");
}

TEST(FrameRateFromHeaders, TimeOverFrameNumber) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0, 3, 4}, 4, 2, 12, false);
    EXPECT_EQ(frame_rate_from_headers(find_frame_files(dir.path().string(), "frame_%04d.exr")),
              12.0);
    ScratchDir ntsc("ntsc");
    test::write_frames(ntsc.path().string(), {7}, 4, 2, 24000.0 / 1001.0, false);
    EXPECT_EQ(frame_rate_from_headers(find_frame_files(ntsc.path().string(), "frame_%04d.exr")),
              23.976);
}

TEST(FrameRateFromHeaders, AStillFrameAndAForeignFrame) {
    ScratchDir dir;
    test::write_frames(dir.path().string(), {0}, 4, 2, 30, false);
    EXPECT_EQ(frame_rate_from_headers(find_frame_files(dir.path().string(), "frame_%04d.exr")),
              24.0);
    // An EXR that reel did not render has no time to take the rate from.
    write_exr(dir / "frame_0001.exr", test::frame_image(1, 4, 2), {}, {});
    EXPECT_EQ(test::error_text([&] {
                  frame_rate_from_headers(find_frame_files(dir.path().string(), "frame_%04d.exr"));
              }),
              dir / "frame_0001.exr" +
                  ": no reel:frame and reel:time_s attributes to take the frame rate from (give "
                  "it with --fps)");
}

}  // namespace
}  // namespace reel
