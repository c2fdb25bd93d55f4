// stats.csv: columns, rows flushed per frame, kept rows of earlier runs, order.

#include "renderer/batch/stats_csv.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "kernels/host/error.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

std::vector<std::string> lines_of(const std::string& path) {
    std::stringstream ss(test::read_text(path));
    std::vector<std::string> lines;
    for (std::string line; std::getline(ss, line);) lines.push_back(line);
    return lines;
}

// Every column set, each to a value whose formatting the row test can tell apart.
FrameStats stats_of(int frame) {
    return {.frame = frame,
            .time_s = frame / 24.0,
            .triangles = 1000 + frame,
            .build_ms = 1.5,
            .trace_ms = 20.25,
            .total_ms = 30,
            .rays = 300,
            .mrays_per_s = 300 / (20.25 * 1e3),
            .sah_cost = 12.5,
            .nodes = 501,
            .leaves = 251,
            .max_depth = 17,
            .max_leaf_tris = 4,
            .device = "cpu",
            .build_large_ms = 0.5,
            .build_medium_ms = 0.25,
            .build_small_ms = 0.75,
            .build_bin_ms = 0.125,
            .build_split_ms = 0.0625,
            .build_partition_ms = 1.25,
            .primary_rays = 100,
            .shadow_rays = 150,
            .secondary_rays = 50,
            .pose_ms = 0.375,
            .upload_bytes = 4096,
            .builder = "lbvh"};
}

TEST(StatsCsv, HeaderHasTheDesignColumnsFirst) {
    EXPECT_EQ(stats_csv_header(),
              "frame,time_s,triangles,build_ms,trace_ms,total_ms,rays,mrays_per_s,sah_cost,nodes,"
              "leaves,max_depth,max_leaf_tris,device,build_large_ms,build_medium_ms,"
              "build_small_ms,primary_rays,shadow_rays,secondary_rays,build_bin_ms,"
              "build_split_ms,build_partition_ms,pose_ms,upload_bytes,builder");
}

TEST(StatsCsv, RowsAreFormattedAndQuoted) {
    EXPECT_EQ(to_csv_row(stats_of(3)),
              "3,0.125,1003,1.500,20.250,30.000,300,0.015,12.500000,501,251,17,4,cpu,0.500,0.250,"
              "0.750,100,150,50,0.125,0.062,1.250,0.375,4096,lbvh");
    FrameStats s = stats_of(0);
    s.device = "GPU \"X\", rev 2";
    const std::string row = to_csv_row(s);
    EXPECT_NE(row.find(",\"GPU \"\"X\"\", rev 2\","), std::string::npos) << row;
}

TEST(StatsCsv, RowFrameIsTheLeadingNumberBeforeAComma) {
    FrameStats stats;
    stats.frame = 12;
    EXPECT_EQ(csv_row_frame(to_csv_row(stats)), 12);
    EXPECT_EQ(csv_row_frame("0,1.5"), 0);
    EXPECT_EQ(csv_row_frame("12"), -1);  // no other field
    EXPECT_EQ(csv_row_frame("-3,x"), -1);
    EXPECT_EQ(csv_row_frame("frame,time_s"), -1);
    EXPECT_EQ(csv_row_frame("99999999999,x"), -1);  // beyond int
    EXPECT_EQ(csv_row_frame(""), -1);
}

TEST(StatsCsv, WritesHeaderThenEachRowAtOnce) {
    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    StatsCsv csv(path, [](int) { return true; });
    EXPECT_EQ(lines_of(path), std::vector<std::string>{stats_csv_header()});
    csv.append(stats_of(0));
    EXPECT_EQ(lines_of(path).size(), 2u);
    csv.append(stats_of(1));
    EXPECT_EQ(lines_of(path), (std::vector<std::string>{stats_csv_header(), to_csv_row(stats_of(0)),
                                                        to_csv_row(stats_of(1))}));
    EXPECT_EQ(csv.frames(), (std::set<int>{0, 1}));
    // The lock file stays (its lock dies with its holder); no temporary does.
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"stats.csv", "stats.csv.lock"}));
}

TEST(StatsCsv, KeepsOnlyTheRowsTheCallerVouchesForAndSortsByFrame) {
    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    test::write_text(path, stats_csv_header() + "\n" + to_csv_row(stats_of(0)) + "\n" +
                               to_csv_row(stats_of(1)) + "\n" + to_csv_row(stats_of(2)) + "\n" +
                               "garbage\n");
    StatsCsv csv(path, [](int f) { return f != 1; });
    EXPECT_TRUE(csv.warnings().empty());
    EXPECT_EQ(lines_of(path), (std::vector<std::string>{stats_csv_header(), to_csv_row(stats_of(0)),
                                                        to_csv_row(stats_of(2))}));
    FrameStats again = stats_of(1);
    again.triangles = 7;
    csv.append(again);  // out of order: in its place at once
    EXPECT_EQ(lines_of(path),
              (std::vector<std::string>{stats_csv_header(), to_csv_row(stats_of(0)),
                                        to_csv_row(again), to_csv_row(stats_of(2))}));
    // A frame rendered again replaces its row.
    again.triangles = 9;
    csv.append(again);
    EXPECT_EQ(lines_of(path)[2], to_csv_row(again));
    EXPECT_EQ(lines_of(path).size(), 4u);
}

TEST(StatsCsv, TwoWritersKeepEachOthersRows) {
    // Two processes on one folder, as two objects here: each change reads the file afresh, so
    // neither writes back a table without the other's rows.
    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    StatsCsv a(path, [](int) { return true; });
    StatsCsv b(path, [](int) { return true; });
    a.append(stats_of(0));
    b.append(stats_of(1));
    a.append(stats_of(3));
    b.append(stats_of(2));
    EXPECT_EQ(lines_of(path),
              (std::vector<std::string>{stats_csv_header(), to_csv_row(stats_of(0)),
                                        to_csv_row(stats_of(1)), to_csv_row(stats_of(2)),
                                        to_csv_row(stats_of(3))}));
}

TEST(StatsCsv, RestoreAddsOnlyAMissingRow) {
    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    StatsCsv csv(path, [](int) { return true; });
    csv.append(stats_of(4));
    EXPECT_FALSE(csv.restore(to_stored_csv_row(stats_of(4))));
    EXPECT_TRUE(csv.restore(to_stored_csv_row(stats_of(2))));
    EXPECT_EQ(lines_of(path),
              (std::vector<std::string>{stats_csv_header(), to_stored_csv_row(stats_of(2)),
                                        to_csv_row(stats_of(4))}));
}

TEST(StatsCsv, StoredRowIsTheRowWithTotalMsEmpty) {
    const FrameStats s = stats_of(3);
    std::string expected = to_csv_row(s);
    expected.replace(expected.find(",30.000,"), 8, ",,");
    EXPECT_EQ(to_stored_csv_row(s), expected);
}

TEST(StatsCsv, RowsOfOtherColumnsAreMigratedByName) {
    // An older reel's file: no pose_ms, upload_bytes and builder, and the device before nodes.
    const std::string old_columns = "frame,time_s,device,nodes,retired_column";
    std::vector<std::string> dropped;
    EXPECT_EQ(migrate_csv_row("5,0.2,\"GPU, X\",77,9", old_columns, &dropped),
              "5,0.2,,,,,,,,77,,,,\"GPU, X\",,,,,,,,,,,,");
    EXPECT_EQ(dropped, std::vector<std::string>{"retired_column"});

    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    test::write_text(path, old_columns + "\n5,0.2,cpu,77,9\n6,0.25,cpu,78,9\n");
    StatsCsv csv(path, [](int) { return true; });
    ASSERT_EQ(csv.warnings().size(), 1u);
    EXPECT_NE(csv.warnings()[0].find("2 rows were written with other columns"), std::string::npos)
        << csv.warnings()[0];
    EXPECT_NE(csv.warnings()[0].find("dropped columns: retired_column"), std::string::npos);
    EXPECT_EQ(lines_of(path), (std::vector<std::string>{
                                  stats_csv_header(), migrate_csv_row("5,0.2,cpu,77", old_columns),
                                  migrate_csv_row("6,0.25,cpu,78", old_columns)}));
}

TEST(StatsCsv, AFileThatIsNoStatisticsFileIsAnErrorAndKept) {
    ScratchDir dir;
    const std::string path = dir / "stats.csv";
    test::write_text(path, "name,value\nx,1\n");
    try {
        StatsCsv csv(path, [](int) { return true; });
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.loc().path, path);
        EXPECT_NE(std::string(e.what()).find("is not a reel statistics file"), std::string::npos);
    }
    EXPECT_EQ(test::read_text(path), "name,value\nx,1\n");
}

}  // namespace
}  // namespace reel
