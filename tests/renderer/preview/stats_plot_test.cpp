// reel stats plot: a stats.csv as the frame loop writes it, drawn with the build stages, the
// trace time and the triangles on the second axis; the errors name the file.

#include "renderer/preview/stats_plot.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "renderer/batch/stats_csv.h"
#include "tests/support/error_text.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

// A stats.csv written by the frame loop's own writer: frames 0, 2, 4, 6 of a device build
// (no large stage: every node is below large_threshold) and a growing triangle count.
std::string write_stats(const ScratchDir& dir) {
    const std::string path = dir / "stats.csv";
    StatsCsv csv(path, [](int) { return false; });
    for (int f = 0; f <= 6; f += 2) {
        FrameStats s;
        s.frame = f;
        s.triangles = 1000 + 100 * f;
        s.build_ms = 3.0 + f;
        s.build_medium_ms = 1.0 + f;
        s.build_small_ms = 2.0;
        s.trace_ms = 50.0 + f;
        s.device = "pthread, \"quoted\"";
        csv.append(s);
    }
    return path;
}

std::vector<std::string> titles(const PlotSpec& spec) {
    std::vector<std::string> t;
    for (const PlotSeries& s : spec.series) t.push_back(s.title + (s.second_y ? " [y2]" : ""));
    return t;
}

TEST(StatsPlot, StagesBuildTraceAndTrianglesOnTheSecondAxis) {
    ScratchDir dir;
    const PlotSpec spec = stats_plot_spec(CsvTable::read(write_stats(dir)), "t");
    // The large stage is all zeros and cannot sit on a log axis: left out.
    EXPECT_EQ(titles(spec),
              (std::vector<std::string>{"build: medium nodes", "build: small nodes", "build",
                                        "trace", "triangles (right axis) [y2]"}));
    EXPECT_TRUE(spec.log_y);
    EXPECT_EQ(spec.y2_label, "triangles");
    EXPECT_EQ(spec.series[2].points,
              (std::vector<std::pair<double, double>>{{0, 3}, {2, 5}, {4, 7}, {6, 9}}));
    EXPECT_EQ(spec.series[4].points.back(), (std::pair<double, double>{6, 1600}));
}

TEST(StatsPlot, EmptyCellsOfMigratedRowsAreLeftOut) {
    ScratchDir dir;
    const std::string path = write_stats(dir);
    // A row an older reel wrote, without the per-stage columns: they come back empty.
    StatsCsv(path, [](int) {
        return true;
    }).restore(migrate_csv_row("8,0.3,1800,9.5,58.0", "frame,time_s,triangles,build_ms,trace_ms"));
    const PlotSpec spec = stats_plot_spec(CsvTable::read(path), "t");
    for (const PlotSeries& s : spec.series) {
        const bool has_frame_8 = std::any_of(s.points.begin(), s.points.end(),
                                             [](const auto& p) { return p.first == 8; });
        EXPECT_EQ(has_frame_8, s.title.rfind("build: ", 0) != 0) << s.title;
    }
}

TEST(StatsPlot, WritesAPngFromARealStatsCsv) {
    ScratchDir dir;
    const std::string csv = write_stats(dir);
    EXPECT_EQ(plot_stats(csv, dir / "stats.png"), 4);
    EXPECT_EQ(test::read_text(dir / "stats.png").substr(1, 3), "PNG");
    // Only the picture stays in the user's folder.
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"stats.csv", "stats.csv.lock", "stats.png"}));
}

TEST(StatsPlot, BadInputsAreErrorsNamingTheFile) {
    ScratchDir dir;
    const std::string csv = dir / "stats.csv";
    const auto error = [&](const std::string& text) {
        test::write_text(csv, text);
        return test::error_text([&] { plot_stats(csv, dir / "stats.png"); });
    };
    EXPECT_EQ(test::error_text([&] { plot_stats(dir / "none.csv", dir / "stats.png"); }),
              dir / "none.csv" +
                  ": no such file (a render's stats.csv; --stats names another file in the "
                  "folder)");
    EXPECT_EQ(error(""), csv + ": empty file, no header");
    EXPECT_EQ(error(stats_csv_header() + "\n"), csv + ": no frames to plot (a header only)");
    EXPECT_EQ(error("frame,triangles\n0,12\n"), csv + ": no column 'build_ms'");
    EXPECT_EQ(error("frame,triangles,build_ms,trace_ms\n0,12,1.5,20\n1,12,1.5\n"),
              csv + ":3: 3 cells, the header has 4");
    EXPECT_EQ(error("frame,triangles,build_ms,trace_ms\n0,12,1.5,fast\n"),
              csv + ": row 1, column 'trace_ms' is not a number: 'fast'");
    EXPECT_FALSE(std::filesystem::exists(dir / "stats.png"));
}

TEST(StatsPlot, MissingGnuplotIsOneLineNamingThePackage) {
    ScratchDir dir;
    write_stats(dir);
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    EXPECT_EQ(test::error_text([&] { plot_stats(dir / "stats.csv", dir / "stats.png"); }),
              "gnuplot not found on PATH: install the Debian package gnuplot-nox");
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"stats.csv", "stats.csv.lock"}));
}

}  // namespace
}  // namespace reel
