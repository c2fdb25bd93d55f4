#pragma once
// PNG plots through gnuplot (Debian's gnuplot-nox: about 2 MB with no Python stack, and its
// pngcairo terminal needs no X server). A plot writes NAME.dat (the points) and NAME.gp (the
// script) beside NAME.png: kept, for the benches, so that a plot can be redrawn or restyled by
// hand; or removed once drawn, where the folder is the user's (`reel stats plot` in a render's
// output). gnuplot runs as a child process (run_program.h), in the plot's folder.

#include <string>
#include <utility>
#include <vector>

#include "renderer/util/run_program.h"

namespace reel {

struct PlotSeries {
    std::string title;
    std::vector<std::pair<double, double>> points;
    std::string style = "linespoints";  // any gnuplot `with` style: points, lines, ...
    bool second_y = false;              // against the right-hand y axis (PlotSpec::y2_label)
    // Text drawn beside each point, one per point (a triangle count, a size); none when empty.
    std::vector<std::string> labels{};
};

struct PlotSpec {
    std::string title, x_label, y_label;
    // The right-hand y axis, drawn from 0 when some series is second_y: a quantity of another
    // unit beside the left axis's (stats plot: triangles beside milliseconds).
    std::string y2_label;
    bool log_x = false, log_y = false;  // log_y is the left axis only
    // Where the key goes, as gnuplot's `set key` takes it: beside the plot by default; "below"
    // where the series' titles are long enough to squeeze the plot from the side.
    std::string key = "outside right top";
    std::vector<PlotSeries> series;
};

inline constexpr ExternalProgram kGnuplot{"gnuplot", "gnuplot-nox"};

// True when `gnuplot` is on PATH.
bool gnuplot_available();

// What stays beside the PNG.
enum class PlotSources {
    kept,    // NAME.dat and NAME.gp, also when gnuplot is missing
    removed  // nothing but the PNG: the points and script go under temporary names
};

// Draws `spec` into `png_path`. Returns false without drawing when gnuplot is missing; throws
// Error when gnuplot fails on the script.
bool draw_plot(const PlotSpec& spec, const std::string& png_path,
               PlotSources sources = PlotSources::kept);

// The gnuplot script for `spec`, reading `dat_path` (one data block per series).
std::string gnuplot_script(const PlotSpec& spec, const std::string& dat_path,
                           const std::string& png_path);

}  // namespace reel
