#pragma once
// `reel stats plot`: a render's stats.csv (renderer/batch/stats_csv.h) as one PNG, the
// per-frame build profile: the BVH build's time per stage (large, medium, small nodes) and in
// all, and the trace time, in ms against the frame number on a log scale (build and trace
// differ by 10x or more), with the triangle count on the right-hand axis. Drawn by gnuplot
// (renderer/plot/plot.h), which also leaves the points (.dat) and script (.gp) beside the PNG.

#include <string>

#include "renderer/plot/csv_table.h"
#include "renderer/plot/plot.h"

namespace reel {

// The plot of `stats`, a stats.csv read back, titled `title`. Needs the columns frame,
// triangles, build_ms and trace_ms (Error naming the file and the column otherwise); the stage
// columns are drawn when present and not all zero (host builders have no stages).
PlotSpec stats_plot_spec(const CsvTable& stats, const std::string& title);

// Reads `csv_path` and draws it into `png_path`; returns the number of frames drawn. Throws
// Error when gnuplot is missing (naming the package gnuplot-nox) before reading anything, and
// Errors naming the file when it is missing, malformed or has no rows.
int plot_stats(const std::string& csv_path, const std::string& png_path);

}  // namespace reel
