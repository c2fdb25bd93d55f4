#pragma once
// Progress of `reel render`, one report per frame on disk. On a terminal: one line rewritten in
// place (carriage return, then erase-to-end-of-line) with frames done/total, the last frame's
// build and trace times, throughput and ETA. Elsewhere (a log file, a farm's captured stdout):
// one plain line per frame, which is what a log should keep.
//
// Our own small line rather than a library: Debian has no maintained C++ progress-bar package
// (`apt-cache search indicators` finds only desktop indicator applets, no libindicators-dev),
// and a bar would add nothing the line does not say.

#include <chrono>
#include <cstdio>
#include <string>

#include "renderer/batch/stats_csv.h"

namespace reel {

// "frames done/total" and the rest as shown on a terminal, without the leading \r or the
// trailing erase: "[ 12/48] frame 11  build 11.2 ms  trace 153.0 ms  6.5 frames/s  eta 6s".
std::string progress_tty_line(const FrameStats& last, int done, int total, double elapsed_s);

// One log line: "frame 11 [12/48] 28000 tris  build 11.2 ms  trace 153.0 ms  1.23 Mrays/s
// total 170 ms  6.5 frames/s  eta 6s".
std::string progress_plain_line(const FrameStats& last, int done, int total, double elapsed_s);

// "42s", "3m07s", "2h05m".
std::string duration_text(double seconds);

class Progress {
  public:
    // `out` null or `quiet`: reports nothing. The clock starts now: create it just before the
    // first frame, so that device setup does not count against the throughput.
    Progress(std::FILE* out, bool tty, bool quiet, int total);

    // The frame `stats.frame` is on disk (called from the writer thread only).
    void frame_done(const FrameStats& stats);

    // Ends the in-place line so that what follows starts on a fresh line.
    void finish();

    // One line about a step after the frames ("making movie out/demo/movie.mp4 ...", "wrote
    // out/demo/movie.mp4 ..."), on its own line in both modes: a step that fails then leaves
    // no half line for the error to run into.
    void note(const std::string& line);

  private:
    std::FILE* out_;
    bool tty_;
    int total_;
    int done_ = 0;
    bool line_open_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace reel
