#include "renderer/batch/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <regex>

#include "tests/support/captured_file.h"

namespace reel {
namespace {

FrameStats some_frame() {
    FrameStats s;
    s.frame = 11;
    s.triangles = 28000;
    s.build_ms = 11.23;
    s.trace_ms = 153.0;
    s.mrays_per_s = 1.234;
    s.total_ms = 170.4;
    return s;
}

// What `Progress` wrote to a temporary file: `frames` frames, then `note` unless empty.
std::string captured(bool tty, bool quiet, int frames, const std::string& note = "") {
    const test::CapturedFile f;
    Progress p(f.get(), tty, quiet, frames);
    for (int i = 0; i < frames; ++i) p.frame_done(some_frame());
    if (!note.empty()) p.note(note);
    p.finish();
    return f.text();
}

TEST(Progress, TerminalLineHasDoneTotalTimesThroughputAndEta) {
    EXPECT_EQ(progress_tty_line(some_frame(), 12, 48, 2.0),
              "[12/48] frame 11  build 11.2 ms  trace 153.0 ms  6.00 frames/s  eta 6s");
    EXPECT_EQ(progress_tty_line(some_frame(), 3, 120, 30.0).substr(0, 10), "[  3/120] ");
}

TEST(Progress, PlainLineIsOneLogLinePerFrame) {
    EXPECT_EQ(progress_plain_line(some_frame(), 12, 48, 2.0),
              "frame 11 [12/48] 28000 tris  build 11.2 ms  trace 153.0 ms  1.23 Mrays/s  "
              "total 170 ms  6.00 frames/s  eta 6s");
}

TEST(Progress, DurationsReadAsSecondsMinutesHours) {
    EXPECT_EQ(duration_text(0.4), "0s");
    EXPECT_EQ(duration_text(59.4), "59s");
    EXPECT_EQ(duration_text(187), "3m07s");
    EXPECT_EQ(duration_text(7500), "2h05m");
}

TEST(Progress, TerminalRewritesOneLineInPlaceAndEndsIt) {
    const std::string text = captured(true, false, 3);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
    EXPECT_EQ(text.back(), '\n');
    EXPECT_NE(text.find("\r[3/3] frame 11"), std::string::npos);
    EXPECT_NE(text.find("\033[K"), std::string::npos);
}

TEST(Progress, NotATerminalWritesPlainLines) {
    const std::string text = captured(false, false, 2);
    EXPECT_EQ(text.find('\r'), std::string::npos);
    EXPECT_EQ(text.find('\033'), std::string::npos);
    EXPECT_TRUE(std::regex_search(
        text, std::regex("^frame 11 \\[1/2\\] .*eta \\d+s\nframe 11 \\[2/2\\] .*eta 0s\n$")))
        << text;
}

TEST(Progress, QuietWritesNothing) {
    EXPECT_EQ(captured(true, true, 2), "");
    EXPECT_EQ(captured(false, true, 2), "");
}

TEST(Progress, NotesAfterTheFramesAreWholeLines) {
    // On a terminal the in-place frame line is ended first; in a log the note is one more line.
    const std::string tty = captured(true, false, 1, "making movie out/movie.mp4 ...");
    EXPECT_TRUE(std::regex_search(
        tty, std::regex("eta 0s\033\\[K\nmaking movie out/movie.mp4 \\.\\.\\.\n$")))
        << tty;
    const std::string log = captured(false, false, 1, "wrote out/movie.mp4");
    EXPECT_TRUE(std::regex_search(log, std::regex("eta 0s\nwrote out/movie.mp4\n$"))) << log;
    EXPECT_EQ(captured(true, true, 1, "wrote out/movie.mp4"), "");
}

}  // namespace
}  // namespace reel
