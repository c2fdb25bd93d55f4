#include "renderer/preview/stats_plot.h"

#include <algorithm>
#include <filesystem>

#include "kernels/host/error.h"

namespace reel {
namespace {

struct Column {
    const char* name;
    const char* title;
    bool required;
};

// What is drawn in milliseconds, in the order of the key.
constexpr Column kMsColumns[] = {{"build_large_ms", "build: large nodes", false},
                                 {"build_medium_ms", "build: medium nodes", false},
                                 {"build_small_ms", "build: small nodes", false},
                                 {"build_ms", "build", true},
                                 {"trace_ms", "trace", true}};

PlotSeries series_of(const CsvTable& stats, const char* column, const char* title) {
    PlotSeries s;
    s.title = title;
    // Points alone would hide the trend of a long render; points make a short one readable.
    s.style = stats.row_count() > 100 ? "lines" : "linespoints";
    // An empty cell is a value the row does not have: a column added after an older reel wrote
    // the row (migrated rows, stats_csv.h). It is left out of the line, not drawn as 0.
    for (std::size_t row = 0; row < stats.row_count(); ++row)
        if (!stats.cell(row, column).empty())
            s.points.emplace_back(stats.number(row, "frame"), stats.number(row, column));
    return s;
}

bool any_positive(const PlotSeries& s) {
    return std::any_of(s.points.begin(), s.points.end(),
                       [](const auto& p) { return p.second > 0; });
}

}  // namespace

PlotSpec stats_plot_spec(const CsvTable& stats, const std::string& title) {
    PlotSpec spec;
    spec.title = title;
    spec.x_label = "frame";
    spec.y_label = "ms (log scale)";
    spec.y2_label = "triangles";
    for (const Column& c : kMsColumns) {
        if (!c.required && !stats.has_column(c.name)) continue;
        PlotSeries s = series_of(stats, c.name, c.title);
        // A log axis cannot show 0 ms: a stage a host builder does not have, or a scene with
        // nothing to build.
        if (any_positive(s)) spec.series.push_back(std::move(s));
    }
    spec.log_y = !spec.series.empty();
    PlotSeries triangles = series_of(stats, "triangles", "triangles (right axis)");
    triangles.second_y = true;
    // Grey and dashed: another unit than the coloured millisecond lines.
    triangles.style = "lines lw 2 dt 2 lc rgb '#606060'";
    spec.series.push_back(std::move(triangles));
    return spec;
}

int plot_stats(const std::string& csv_path, const std::string& png_path) {
    require_program(kGnuplot);
    if (!std::filesystem::is_regular_file(csv_path))
        throw Error(
            FileLoc{csv_path},
            "no such file (a render's stats.csv; --stats names another file in the folder)");
    const CsvTable stats = CsvTable::read(csv_path);
    if (stats.row_count() == 0) throw Error(FileLoc{csv_path}, "no frames to plot (a header only)");
    const PlotSpec spec =
        stats_plot_spec(stats, csv_path + ": " + std::to_string(stats.row_count()) + " frames");
    draw_plot(spec, png_path, PlotSources::removed);
    return static_cast<int>(stats.row_count());
}

}  // namespace reel
