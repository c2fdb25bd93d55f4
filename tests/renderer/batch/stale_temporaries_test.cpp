// Temporaries a killed render leaves (frame.exr.tmp-<host>-<pid>): parsed back, and removed by
// --resume only when their writer is gone from this host; a live process's and another host's
// stay. Process 999999999 stands for a dead one: above every Linux pid_max (at most 2^22).

#include "renderer/batch/stale_temporaries.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "renderer/batch/frame_loop.h"
#include "renderer/util/temporary_file.h"
#include "tests/support/demo_job.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

constexpr long kGonePid = 999999999;

std::string temporary_of(const std::string& target, const std::string& host, long pid) {
    return target + ".tmp-" + host + "-" + std::to_string(pid);
}

TEST(StaleTemporaries, NamesParseBackIntoTargetHostAndPid) {
    TemporaryName name;
    ASSERT_TRUE(parse_temporary_name("/o/frame_0003.exr.tmp-node_7.farm-1234", name));
    EXPECT_EQ(name.target, "/o/frame_0003.exr");
    EXPECT_EQ(name.host, "node_7.farm");
    EXPECT_EQ(name.pid, 1234);
    EXPECT_FALSE(parse_temporary_name("/o/frame_0003.exr", name));
    EXPECT_FALSE(parse_temporary_name("/o/frame_0003.exr.tmp-1234", name));  // no host
    EXPECT_FALSE(parse_temporary_name("/o/frame_0003.exr.tmp-host-12x", name));
    EXPECT_FALSE(parse_temporary_name("/o/frame_0003.exr.tmp-host-", name));
}

TEST(StaleTemporaries, TheWriterNamesThisHostAndProcess) {
    TemporaryName name;
    ASSERT_TRUE(parse_temporary_name(temporary_path("/x/a.exr"), name));
    EXPECT_EQ(name.target, "/x/a.exr");
    EXPECT_EQ(name.host, temporary_host_name());
    EXPECT_EQ(name.pid, static_cast<long>(::getpid()));
    EXPECT_EQ(temporary_host_name().find('-'), std::string::npos);
}

TEST(StaleTemporaries, OnlyADeadLocalWritersFilesGo) {
    ScratchDir dir;
    const std::string frame = dir / "frame_0001.exr", preview = dir / "frame_0001.png";
    const std::string host = temporary_host_name();
    const std::string dead =
        dir.write("frame_0001.exr.tmp-" + host + "-" + std::to_string(kGonePid), "partial");
    const std::string dead_png =
        dir.write("frame_0001.png.tmp-" + host + "-" + std::to_string(kGonePid), "partial");
    const std::string live = temporary_of(frame, host, ::getpid());
    const std::string remote = temporary_of(frame, "other_host", kGonePid);
    const std::string unrelated = temporary_of(dir / "notes.txt", host, kGonePid);
    for (const std::string& p : {live, remote, unrelated}) test::write_text(p, "x");

    const StaleTemporaries stale = remove_stale_temporaries({frame, preview});
    ASSERT_EQ(stale.removed.size(), 2u);
    EXPECT_NE(stale.removed[0].find(": removed, process 999999999 on " + host + " is gone"),
              std::string::npos)
        << stale.removed[0];
    EXPECT_FALSE(std::filesystem::exists(dead));
    EXPECT_FALSE(std::filesystem::exists(dead_png));
    ASSERT_EQ(stale.kept.size(), 2u);
    for (const std::string& p : {live, remote, unrelated})
        EXPECT_TRUE(std::filesystem::exists(p)) << p;
    const std::string kept = stale.kept[0] + "\n" + stale.kept[1];
    EXPECT_NE(kept.find("is still running"), std::string::npos) << kept;
    EXPECT_NE(kept.find("which this machine cannot see"), std::string::npos) << kept;
}

// A writer in another PID namespace under the same host name: its pid looks gone from here,
// but it holds the temporary's lock, so the file stays; once the lock is released it goes.
TEST(StaleTemporaries, ALockedTemporaryStaysWhateverItsPid) {
    ScratchDir dir;
    const std::string frame = dir / "frame_0001.exr";
    const std::string temporary = temporary_of(frame, temporary_host_name(), kGonePid);
    {
        const TemporaryLock lock(temporary);
        ASSERT_TRUE(std::filesystem::exists(temporary));
        const StaleTemporaries stale = remove_stale_temporaries({frame});
        EXPECT_TRUE(stale.removed.empty());
        ASSERT_EQ(stale.kept.size(), 1u);
        EXPECT_NE(stale.kept[0].find("a live writer holds it"), std::string::npos) << stale.kept[0];
        EXPECT_TRUE(std::filesystem::exists(temporary));
    }
    EXPECT_EQ(remove_stale_temporaries({frame}).removed.size(), 1u);
    EXPECT_FALSE(std::filesystem::exists(temporary));
}

TEST(StaleTemporaries, ResumeClearsThemAndSaysSo) {
    ScratchDir dir;
    const Job job = parse_job(test::demo_job_yaml(2, 32, 18, 1), dir / "job.yaml");
    std::filesystem::create_directories(dir / "out");
    const std::string dead = dir.write(
        "out/frame_0001.exr.tmp-" + temporary_host_name() + "-" + std::to_string(kGonePid),
        "partial");
    std::FILE* warnings = std::tmpfile();
    FrameLoopOptions o;
    o.quiet = true;
    o.resume = true;
    o.warnings = warnings;
    const FrameLoopSummary s = render_job(job, o);
    EXPECT_EQ(s.rendered, 2);
    EXPECT_FALSE(std::filesystem::exists(dead));
    std::rewind(warnings);
    char line[512] = {};
    ASSERT_NE(std::fgets(line, sizeof line, warnings), nullptr);
    std::fclose(warnings);
    EXPECT_EQ(std::string(line), "warning: " + dead + ": removed, process 999999999 on " +
                                     temporary_host_name() + " is gone\n");
    EXPECT_EQ(dir.list(dir.path() / "out"),
              (std::vector<std::string>{"frame_0000.exr", "frame_0001.exr", "stats.csv",
                                        "stats.csv.lock"}));
}

}  // namespace
}  // namespace reel
