// The frame loop's batch options in process: shards, a stop request, the summary.

#include <gtest/gtest.h>
#include <signal.h>

#include <sstream>

#include "renderer/batch/frame_loop.h"
#include "renderer/batch/stats_csv.h"
#include "tests/support/demo_job.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

namespace fs = std::filesystem;
using test::csv_frames;
using test::ScratchDir;

Job tiny_job(const ScratchDir& dir, int frames) {
    return parse_job(test::demo_job_yaml(frames, 32, 18, 1), dir / "job.yaml");
}

FrameLoopOptions quiet() {
    FrameLoopOptions o;
    o.quiet = true;
    return o;
}

TEST(FrameLoopBatch, ShardRendersItsFramesIntoItsOwnCsv) {
    ScratchDir dir;
    const Job job = tiny_job(dir, 5);
    FrameLoopOptions o = quiet();
    o.shard = Shard{1, 2};
    const FrameLoopSummary s = render_job(job, o);
    EXPECT_EQ(s.frames, 2);
    EXPECT_EQ(s.rendered, 2);
    EXPECT_EQ(s.stats_path, dir / "out/stats.shard-1-of-2.csv");
    EXPECT_EQ(dir.list(dir.path() / "out"),
              (std::vector<std::string>{"frame_0001.exr", "frame_0003.exr",
                                        "stats.shard-1-of-2.csv", "stats.shard-1-of-2.csv.lock"}));
    EXPECT_EQ(csv_frames(s.stats_path), (std::vector<int>{1, 3}));
}

TEST(FrameLoopBatch, ResumedShardKeepsItsCsvConsistent) {
    ScratchDir dir;
    const Job job = tiny_job(dir, 6);
    FrameLoopOptions o = quiet();
    o.shard = Shard{0, 2, ShardMode::blocks};  // frames 0, 1, 2
    render_job(job, o);
    fs::remove(dir / "out/frame_0001.exr");
    // A frame of another shard in this shard's CSV (say, from a run with another mode) goes.
    {
        FrameStats other;
        other.frame = 4;
        std::ofstream(dir / "out/stats.shard-0-of-2.csv", std::ios::app)
            << to_csv_row(other) << "\n";
        test::write_text(dir / "out/frame_0004.exr", "x");
    }
    o.resume = true;
    const FrameLoopSummary s = render_job(job, o);
    EXPECT_EQ(s.rendered, 1);
    EXPECT_EQ(s.skipped, 2);
    EXPECT_EQ(csv_frames(s.stats_path), (std::vector<int>{0, 1, 2}));
}

TEST(FrameLoopBatch, StopRequestEndsTheLoopWithFramesLeft) {
    ScratchDir dir;
    const Job job = tiny_job(dir, 3);
    const std::atomic<int> stop{SIGINT};
    FrameLoopOptions o = quiet();
    o.stop = &stop;
    const FrameLoopSummary s = render_job(job, o);
    EXPECT_EQ(s.stop_signal, SIGINT);
    EXPECT_EQ(s.rendered, 0);
    EXPECT_EQ(s.left, 3);
    EXPECT_NE(s.line().find("3 left"), std::string::npos);
    EXPECT_EQ(dir.list(dir.path() / "out"),
              (std::vector<std::string>{"stats.csv", "stats.csv.lock"}));
    EXPECT_TRUE(csv_frames(dir / "out/stats.csv").empty());
}

TEST(FrameLoopBatch, SummaryHasMeanMedianMaxAndSahCost) {
    ScratchDir dir;
    const FrameLoopSummary s = render_job(tiny_job(dir, 3), quiet());
    EXPECT_EQ(s.stop_signal, 0);
    EXPECT_EQ(s.left, 0);
    EXPECT_GT(s.mean_sah_cost, 0.0);
    EXPECT_LE(s.median_trace_ms, s.max_trace_ms);
    EXPECT_LE(s.mean_build_ms, s.max_build_ms);
    const std::string text = s.text();
    EXPECT_EQ(text.rfind("rendered 3 of 3 frames (0 skipped) in ", 0), 0u) << text;
    EXPECT_NE(text.find("\n  build ms: mean "), std::string::npos) << text;
    EXPECT_NE(text.find("median "), std::string::npos) << text;
    EXPECT_NE(text.find("\n  trace ms: mean "), std::string::npos) << text;
    EXPECT_NE(text.find("\n  mean SAH cost "), std::string::npos) << text;
}

}  // namespace
}  // namespace reel
