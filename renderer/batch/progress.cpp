#include "renderer/batch/progress.h"

#include <cmath>

namespace reel {
namespace {

std::string printf_text(const char* fmt, auto... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

double throughput(int done, double elapsed_s) { return elapsed_s > 0 ? done / elapsed_s : 0.0; }

std::string eta_text(int done, int total, double elapsed_s) {
    if (done <= 0) return "?";
    return duration_text(elapsed_s / done * (total - done));
}

}  // namespace

std::string duration_text(double seconds) {
    const long long s = std::llround(std::max(0.0, seconds));
    if (s < 60) return std::to_string(s) + "s";
    auto two = [](long long v) { return (v < 10 ? "0" : "") + std::to_string(v); };
    if (s < 3600) return std::to_string(s / 60) + "m" + two(s % 60) + "s";
    return std::to_string(s / 3600) + "h" + two(s / 60 % 60) + "m";
}

std::string progress_tty_line(const FrameStats& last, int done, int total, double elapsed_s) {
    const int width = static_cast<int>(std::to_string(total).size());
    return printf_text("[%*d/%d] frame %d  build %.1f ms  trace %.1f ms  %.2f frames/s  eta %s",
                       width, done, total, last.frame, last.build_ms, last.trace_ms,
                       throughput(done, elapsed_s), eta_text(done, total, elapsed_s).c_str());
}

std::string progress_plain_line(const FrameStats& last, int done, int total, double elapsed_s) {
    return printf_text(
        "frame %d [%d/%d] %d tris  build %.1f ms  trace %.1f ms  %.2f Mrays/s  total %.0f ms  "
        "%.2f frames/s  eta %s",
        last.frame, done, total, last.triangles, last.build_ms, last.trace_ms, last.mrays_per_s,
        last.total_ms, throughput(done, elapsed_s), eta_text(done, total, elapsed_s).c_str());
}

Progress::Progress(std::FILE* out, bool tty, bool quiet, int total)
    : out_(quiet ? nullptr : out),
      tty_(tty),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

void Progress::frame_done(const FrameStats& stats) {
    ++done_;
    if (!out_) return;
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (tty_) {
        // \033[K erases what a longer previous line left to the right.
        std::fprintf(out_, "\r%s\033[K",
                     progress_tty_line(stats, done_, total_, elapsed_s).c_str());
        line_open_ = true;
    } else {
        std::fprintf(out_, "%s\n", progress_plain_line(stats, done_, total_, elapsed_s).c_str());
    }
    std::fflush(out_);
}

void Progress::finish() {
    if (out_ && line_open_) {
        std::fputc('\n', out_);
        std::fflush(out_);
    }
    line_open_ = false;
}

void Progress::note(const std::string& line) {
    if (!out_) return;
    finish();
    std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
}

}  // namespace reel
