#include "renderer/plot/plot.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "kernels/host/error.h"

namespace reel {
namespace {

std::string escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

std::string with_extension(const std::string& png_path, const std::string& ext) {
    return std::filesystem::path(png_path).replace_extension(ext).string();
}

}  // namespace

bool gnuplot_available() { return !find_program(kGnuplot.name).empty(); }

std::string gnuplot_script(const PlotSpec& spec, const std::string& dat_path,
                           const std::string& png_path) {
    std::string s = "set terminal pngcairo size 900,540 noenhanced font \"sans,10\"\n";
    s += "set output \"" + escape(png_path) + "\"\n";
    s += "set title \"" + escape(spec.title) + "\"\n";
    s += "set xlabel \"" + escape(spec.x_label) + "\"\n";
    s += "set ylabel \"" + escape(spec.y_label) + "\"\n";
    s += "set grid\nset key " + spec.key + "\n";
    if (spec.log_x) s += "set logscale x\n";
    if (spec.log_y) s += "set logscale y\n";
    const bool second_y = std::any_of(spec.series.begin(), spec.series.end(),
                                      [](const PlotSeries& p) { return p.second_y; });
    if (second_y) {
        // The right-hand axis gets its own tics, so the left one must not mirror onto it.
        s += "set y2label \"" + escape(spec.y2_label) + "\"\n";
        s += "set y2tics\nset ytics nomirror\nset y2range [0:*]\n";
    }
    s += "plot ";
    for (std::size_t i = 0; i < spec.series.size(); ++i) {
        const PlotSeries& series = spec.series[i];
        const std::string block = "\"" + escape(dat_path) + "\" index " + std::to_string(i);
        const std::string axes = series.second_y ? " axes x1y2" : "";
        if (i) s += ", \\\n     ";
        s += block + " using 1:2" + axes + " with " + series.style + " title \"" +
             escape(series.title) + "\"";
        if (!series.labels.empty())
            s += ", \\\n     " + block + " using 1:2:3" + axes +
                 " with labels offset char 0.6,0.6 left font \",8\" notitle";
    }
    return s + "\n";
}

namespace {

// Removes the files it names when destroyed: the sources of a PlotSources::removed plot, on
// every way out of draw_plot().
struct RemovedOnExit {
    std::vector<std::string> paths;
    ~RemovedOnExit() {
        std::error_code ignored;
        for (const std::string& p : paths) std::filesystem::remove(p, ignored);
    }
};

}  // namespace

bool draw_plot(const PlotSpec& spec, const std::string& png_path, PlotSources sources) {
    // Temporary names carry the process id, so that two plots of one folder at once do not
    // share their sources.
    const std::string suffix =
        sources == PlotSources::kept ? "" : ".tmp-" + std::to_string(::getpid());
    const std::string dat = with_extension(png_path, suffix + ".dat");
    const std::string gp = with_extension(png_path, suffix + ".gp");
    RemovedOnExit removed;
    if (sources == PlotSources::removed) removed.paths = {dat, gp};
    {
        std::ofstream out(dat);
        if (!out) throw Error(dat + ": cannot write");
        for (const PlotSeries& series : spec.series) {
            out << "# " << series.title << '\n';
            // gnuplot rejects an empty block; a NaN point keeps the block and draws nothing.
            if (!series.labels.empty() && series.labels.size() != series.points.size())
                throw InternalError("plot series '" + series.title +
                                    "': " + std::to_string(series.labels.size()) + " labels for " +
                                    std::to_string(series.points.size()) + " points");
            if (series.points.empty()) out << "nan nan\n";
            for (std::size_t i = 0; i < series.points.size(); ++i) {
                out << series.points[i].first << ' ' << series.points[i].second;
                // A third column, quoted, when the series is labelled (gnuplot's `with labels`).
                if (!series.labels.empty()) out << " \"" << escape(series.labels[i]) << '"';
                out << '\n';
            }
            out << "\n\n";
        }
    }
    {
        std::ofstream out(gp);
        if (!out) throw Error(gp + ": cannot write");
        out << gnuplot_script(spec, std::filesystem::path(dat).filename().string(),
                              std::filesystem::path(png_path).filename().string());
    }
    if (spec.series.empty() || !gnuplot_available()) return false;
    // Run in the plot's folder so the script's relative names resolve.
    const ProgramRun run = run_program(kGnuplot, {std::filesystem::path(gp).filename().string()},
                                       std::filesystem::path(png_path).parent_path().string());
    if (run.exit_code != 0)
        throw Error("gnuplot failed on " + gp + " (exit " + std::to_string(run.exit_code) +
                    "): " + output_tail(run.output));
    return true;
}

}  // namespace reel
