#include "renderer/batch/stats_merge.h"

#include <gtest/gtest.h>

#include <sstream>

#include "kernels/host/error.h"
#include "renderer/batch/stats_csv.h"
#include "tests/support/demo_job.h"
#include "tests/support/error_text.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

// A shard file of `dir` with one row per frame.
void write_shard(const ScratchDir& dir, int index, int count, const std::vector<int>& frames,
                 const std::string& stats = "stats.csv") {
    std::string text = stats_csv_header() + "\n";
    for (const int f : frames) {
        FrameStats s;
        s.frame = f;
        s.triangles = 100 + f;
        s.device = "cpu";
        text += to_csv_row(s) + "\n";
    }
    const std::filesystem::path name(stats);
    test::write_text(dir / (name.stem().string() + ".shard-" + std::to_string(index) + "-of-" +
                            std::to_string(count) + name.extension().string()),
                     text);
}

// The message merge_shard_stats() refuses `dir` with; a failure and "" when it merges.
std::string merge_error(const ScratchDir& dir, const StatsMergeOptions& options = {}) {
    return test::error_text([&] { merge_shard_stats(dir.path().string(), options); });
}

TEST(StatsMerge, CombinesShardsSortedByFrame) {
    ScratchDir dir;
    write_shard(dir, 0, 3, {0, 3, 6});
    write_shard(dir, 1, 3, {1, 4});
    write_shard(dir, 2, 3, {2, 5});
    const StatsMergeResult r = merge_shard_stats(dir.path().string(), {});
    EXPECT_EQ(r.rows, 7);
    EXPECT_EQ(r.path, dir / "stats.csv");
    ASSERT_EQ(r.shard_files.size(), 3u);
    EXPECT_EQ(r.shard_files[1], dir / "stats.shard-1-of-3.csv");
    EXPECT_EQ(test::csv_frames(r.path), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
    // The shard files stay; no temporary file is left.
    EXPECT_EQ(dir.list().size(), 4u);
}

TEST(StatsMerge, MissingShardFileIsNamed) {
    ScratchDir dir;
    write_shard(dir, 0, 4, {0});
    write_shard(dir, 2, 4, {2});
    const std::string e = merge_error(dir);
    EXPECT_NE(e.find("missing shard statistics files stats.shard-1-of-4.csv, "
                     "stats.shard-3-of-4.csv"),
              std::string::npos)
        << e;
    EXPECT_FALSE(std::filesystem::exists(dir / "stats.csv"));
}

TEST(StatsMerge, ShardFilesOfDifferentCountsAreRefused) {
    ScratchDir dir;
    write_shard(dir, 0, 1, {0, 1});
    write_shard(dir, 0, 2, {0});
    write_shard(dir, 1, 2, {1});
    EXPECT_NE(merge_error(dir).find("different shard counts: stats.shard-0-of-1.csv and "
                                    "stats.shard-0-of-2.csv"),
              std::string::npos);
}

TEST(StatsMerge, NoShardFilesIsAnError) {
    ScratchDir dir;
    EXPECT_NE(merge_error(dir).find("no shard statistics files (stats.shard-I-of-N.csv)"),
              std::string::npos);
}

TEST(StatsMerge, DuplicateFramesNameTheFramesAndFiles) {
    ScratchDir dir;
    write_shard(dir, 0, 2, {0, 1, 2});
    write_shard(dir, 1, 2, {2, 3});
    const std::string e = merge_error(dir);
    EXPECT_NE(e.find("1 duplicate frame: 2 in stats.shard-0-of-2.csv, stats.shard-1-of-2.csv"),
              std::string::npos)
        << e;
}

TEST(StatsMerge, HolesAreFoundWithoutAFrameList) {
    ScratchDir dir;
    // Round-robin shards of 0..10 step 2 where shard 1 stopped after its first frame.
    write_shard(dir, 0, 2, {0, 4, 8});
    write_shard(dir, 1, 2, {2});
    const std::string e = merge_error(dir);
    EXPECT_NE(e.find("1 missing frame 6 (stats.shard-1-of-2.csv (round-robin shard 1) lacks 6)"),
              std::string::npos)
        << e;
}

TEST(StatsMerge, FrameListFindsMissingEndsAndNamesTheShard) {
    ScratchDir dir;
    write_shard(dir, 0, 2, {0, 1, 2});
    write_shard(dir, 1, 2, {3});
    StatsMergeOptions o;
    o.expected_frames = std::vector<int>{0, 1, 2, 3, 4, 5};
    const std::string e = merge_error(dir, o);
    EXPECT_NE(e.find("2 missing frames 4-5 (stats.shard-1-of-2.csv (blocks shard 1) lacks 4-5)"),
              std::string::npos)
        << e;
    o.expected_frames = std::vector<int>{0, 1, 2};
    EXPECT_NE(merge_error(dir, o).find("frames outside the expected list: 3"), std::string::npos);
}

TEST(StatsMerge, RefusesToReplaceStatsCsvUnlessOverwrite) {
    ScratchDir dir;
    write_shard(dir, 0, 1, {0, 1});
    test::write_text(dir / "stats.csv", "precious");
    EXPECT_NE(merge_error(dir).find("exists already; use --overwrite"), std::string::npos);
    EXPECT_EQ(test::read_text(dir / "stats.csv"), "precious");
    StatsMergeOptions o;
    o.overwrite = true;
    EXPECT_EQ(merge_shard_stats(dir.path().string(), o).rows, 2);
    EXPECT_EQ(test::csv_frames(dir / "stats.csv"), (std::vector<int>{0, 1}));
}

TEST(StatsMerge, ShardFilesOfOtherColumnsAreMigrated) {
    ScratchDir dir;
    test::write_text(dir / "stats.shard-0-of-2.csv", "frame,time_s,retired\n0,0,7\n");
    write_shard(dir, 1, 2, {1});
    EXPECT_EQ(merge_shard_stats(dir.path().string(), {}).rows, 2);
    const std::string merged = test::read_text(dir / "stats.csv");
    EXPECT_EQ(merged.substr(0, merged.find('\n')), stats_csv_header());
    EXPECT_NE(merged.find("\n" + migrate_csv_row("0,0", "frame,time_s") + "\n"), std::string::npos)
        << merged;
    EXPECT_EQ(test::csv_frames(dir / "stats.csv"), (std::vector<int>{0, 1}));
}

TEST(StatsMerge, ForeignColumnsAndBadRowsNameFileAndLine) {
    ScratchDir dir;
    test::write_text(dir / "stats.shard-0-of-1.csv", "name,other\n0,1\n");
    try {
        merge_shard_stats(dir.path().string(), {});
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().path, dir / "stats.shard-0-of-1.csv");
        EXPECT_EQ(e.loc().line, 1);
    }
    test::write_text(dir / "stats.shard-0-of-1.csv", stats_csv_header() + "\n0,1\nbroken\n");
    try {
        merge_shard_stats(dir.path().string(), {});
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().line, 3);
    }
}

TEST(StatsMerge, CustomStatsNameIsUsedForShardsAndResult) {
    ScratchDir dir;
    write_shard(dir, 0, 1, {5}, "run.csv");
    StatsMergeOptions o;
    o.stats = "run.csv";
    EXPECT_EQ(merge_shard_stats(dir.path().string(), o).path, dir / "run.csv");
}

TEST(StatsMerge, FrameListSummaryJoinsRuns) {
    EXPECT_EQ(frame_list_summary({7, 0, 1, 2, 3, 9, 10}), "0-3, 7, 9-10");
    EXPECT_EQ(frame_list_summary({0, 2, 4, 6}, 2), "0, 2, ... (4 frames)");
    EXPECT_EQ(frame_list_summary({}), "");
}

}  // namespace
}  // namespace reel
