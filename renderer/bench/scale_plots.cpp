#include "renderer/bench/scale_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "kernels/host/error.h"
#include "renderer/plot/csv_table.h"
#include "renderer/plot/plot.h"
#include "renderer/util/format.h"

namespace reel {
namespace {

// A scene as the plots' keys name it, short: a mesh file by its file name, a builtin without
// "builtin:", the instanced meshes as "instanced" (a run has at most one such scene).
std::string scene_name(const std::string& mesh, const std::string& source = "") {
    if (source == "file") return std::filesystem::path(mesh).filename().string();
    const std::string builtin = "builtin:", instanced = "instanced";
    if (source == instanced || mesh.rfind(instanced + ":", 0) == 0) return instanced;
    return mesh.rfind(builtin, 0) == 0 ? mesh.substr(builtin.size()) : mesh;
}

// A point's label: its triangle count to two or three figures ("104K", "1.0M"), as the
// instanced scenes' counts are not round.
std::string point_label(long long triangles) {
    if (triangles >= 1000000) return format("%.1fM", static_cast<double>(triangles) / 1e6);
    if (triangles >= 1000) return format("%.0fK", static_cast<double>(triangles) / 1e3);
    return std::to_string(triangles);
}

// The gnuplot style of a point series: a colour per builder (or candidate), a point shape per
// scene, numbered in the order they come; filled, or open for a candidate's.
class PointStyles {
  public:
    std::string style(const std::string& builder, const std::string& scene, bool open = false) {
        const std::size_t colour = colours_.emplace(builder, colours_.size() + 1).first->second;
        const std::size_t shape = shapes_.emplace(scene, shapes_.size()).first->second;
        // gnuplot's circle, square, triangle, diamond and pentagon, filled and open.
        static constexpr int kFilled[] = {7, 5, 9, 13, 15};
        static constexpr int kOpen[] = {6, 4, 8, 12, 14};
        const int type = (open ? kOpen : kFilled)[shape % std::size(kFilled)];
        return "points pointsize " + std::string(open ? "1.8" : "1.3") + " pointtype " +
               std::to_string(type) + " linecolor " + std::to_string(colour);
    }

  private:
    std::map<std::string, std::size_t> colours_, shapes_;
};

// The worst finite value of `column` over `rows`; nan when none is finite or the column is
// absent (an older scale.csv).
double worst(const CsvTable& t, const std::vector<std::size_t>& rows, const char* column) {
    double w = NAN;
    if (!t.has_column(column)) return w;
    for (const std::size_t r : rows) {
        const double v = t.number(r, column);
        if (std::isfinite(v) && !(v <= w)) w = v;
    }
    return w;
}

// The rows of scale.csv with a finite `y` and sah_over_sweep, by builder and scene in the
// order they first come, as labelled point series (y against sah_over_sweep). With
// `error_key`, each key names the series' worst image error against the reference tree.
std::vector<PlotSeries> builder_series(const CsvTable& t, const char* y, bool error_key,
                                       PointStyles& styles) {
    std::vector<std::pair<std::string, std::string>> order;  // (builder, scene)
    std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> rows;
    // Older scale.csv files may lack the columns (frame_ms, source): no points then.
    for (const char* column : {y, "sah_over_sweep", "source"})
        if (!t.has_column(column)) return {};
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        if (!std::isfinite(t.number(r, y)) || !std::isfinite(t.number(r, "sah_over_sweep")))
            continue;
        const std::pair<std::string, std::string> key = {
            t.cell(r, "builder"), scene_name(t.cell(r, "mesh"), t.cell(r, "source"))};
        auto [it, added] = rows.try_emplace(key);
        if (added) order.push_back(key);
        it->second.push_back(r);
    }
    std::vector<PlotSeries> series;
    for (const auto& key : order) {
        const std::vector<std::size_t>& in = rows.at(key);
        PlotSeries s;
        s.title = key.first + ", " + key.second;
        if (error_key) {
            const double mismatch = worst(t, in, "hit_mismatch");
            const double rmse = worst(t, in, "whitted_rmse_spp4");
            if (std::isfinite(mismatch)) s.title += format(" (mismatch <= %.3g", mismatch);
            if (std::isfinite(mismatch) && std::isfinite(rmse))
                s.title += format(", rmse <= %.3g", rmse);
            if (std::isfinite(mismatch)) s.title += ")";
        }
        s.style = styles.style(key.first, key.second);
        for (const std::size_t r : in) {
            s.points.emplace_back(t.number(r, "sah_over_sweep"), t.number(r, y));
            s.labels.push_back(point_label(static_cast<long long>(t.number(r, "triangles"))));
        }
        series.push_back(std::move(s));
    }
    return series;
}

bool draw_against_sah(PlotSpec spec, const std::string& dir, const char* png) {
    spec.x_label = "SAH cost / the sweep oracle's (point labels: triangles)";
    spec.log_y = true;
    spec.key = "below";
    return draw_plot(spec, (std::filesystem::path(dir) / png).string());
}

}  // namespace

const std::vector<std::string>& candidates_csv_columns() {
    static const std::vector<std::string> columns = {"candidate", "scene",          "triangles",
                                                     "build_ms",  "sah_over_sweep", "note"};
    return columns;
}

std::vector<CandidatePoint> read_candidates(const std::string& path) {
    const CsvTable t = CsvTable::read(path);
    if (t.columns() != candidates_csv_columns()) {
        std::string have, want;
        for (const std::string& c : t.columns()) have += (have.empty() ? "" : ",") + c;
        for (const std::string& c : candidates_csv_columns()) want += (want.empty() ? "" : ",") + c;
        throw Error(path + ": the header is '" + have + "', expected '" + want + "'");
    }
    std::vector<CandidatePoint> points;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        const std::string row = path + ": row " + std::to_string(r + 1);
        auto positive = [&](const char* column) {
            const double v = t.number(r, column);
            if (!(v > 0) || !std::isfinite(v))
                throw Error(row + ", column '" + column + "' must be a positive number, got '" +
                            t.cell(r, column) + "'");
            return v;
        };
        CandidatePoint p;
        p.candidate = t.cell(r, "candidate");
        p.scene = t.cell(r, "scene");
        if (p.candidate.empty() || p.scene.empty())
            throw Error(row + ": the candidate and the scene must be named");
        const double triangles = positive("triangles");
        if (triangles != std::floor(triangles) || triangles > 1e15)
            throw Error(row + ", column 'triangles' must be a whole number, got '" +
                        t.cell(r, "triangles") + "'");
        p.triangles = static_cast<long long>(triangles);
        p.build_ms = positive("build_ms");
        p.sah_over_sweep = positive("sah_over_sweep");
        p.note = t.cell(r, "note");
        points.push_back(std::move(p));
    }
    return points;
}

bool plot_scale(const std::string& dir) {
    const CsvTable t = CsvTable::read((std::filesystem::path(dir) / "scale.csv").string());
    PlotSpec spec;
    spec.title = "build time against triangle count (points: mesh files; dashed: instanced meshes)";
    spec.x_label = "triangles";
    spec.y_label = "build ms (median)";
    spec.log_x = spec.log_y = true;
    // Older scale.csv files have no source column: every row was procedural then.
    const bool has_source = t.has_column("source");
    // A builder's mesh-file points take the colour of its procedural line.
    std::map<std::string, int> colour;
    std::map<std::string, PlotSeries> procedural, files, instanced;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        const std::string& builder = t.cell(r, "builder");
        const std::string lc =
            " linecolor " +
            std::to_string(colour.emplace(builder, colour.size() + 1).first->second);
        const std::string source = has_source ? t.cell(r, "source") : "procedural";
        const bool file = source == "file", copies = source == "instanced";
        PlotSeries& s = file ? files[builder] : copies ? instanced[builder] : procedural[builder];
        s.title = file     ? builder + " (mesh files)"
                  : copies ? builder + " (instanced meshes)"
                           : builder;
        s.style = (file     ? "points pointtype 7 pointsize 1.5"
                   : copies ? "linespoints dashtype 2 pointtype 6"
                            : "linespoints") +
                  lc;
        s.points.emplace_back(t.number(r, "triangles"), t.number(r, "build_ms_median"));
    }
    for (auto* group : {&procedural, &instanced, &files})
        for (auto& [name, s] : *group) {
            std::sort(s.points.begin(), s.points.end());
            spec.series.push_back(std::move(s));
        }
    return draw_plot(spec, (std::filesystem::path(dir) / "scale.png").string());
}

bool plot_scale_frame_error(const std::string& dir) {
    const CsvTable t = CsvTable::read(path_in(dir, "scale.csv"));
    PlotSpec spec;
    spec.title =
        "frame (build + cast) against tree quality; key: worst error against the reference tree";
    spec.y_label = "frame ms (build + cast medians)";
    PointStyles styles;
    spec.series = builder_series(t, "frame_ms", true, styles);
    return draw_against_sah(spec, dir, "scale_frame_error.png");
}

bool plot_scale_front(const std::string& dir, const std::vector<CandidatePoint>& candidates) {
    const CsvTable t = CsvTable::read(path_in(dir, "scale.csv"));
    PlotSpec spec;
    spec.title = "build time against tree quality, per builder (open: candidates not kept)";
    spec.y_label = "build ms (median)";
    PointStyles styles;
    spec.series = builder_series(t, "build_ms_median", false, styles);
    // A candidate's points take a colour of their own and an open shape.
    std::vector<std::pair<std::string, std::string>> order;
    std::map<std::pair<std::string, std::string>, PlotSeries> by_key;
    for (const CandidatePoint& c : candidates) {
        const std::pair<std::string, std::string> key = {c.candidate, scene_name(c.scene)};
        auto [it, added] = by_key.try_emplace(key);
        PlotSeries& s = it->second;
        if (added) {
            order.push_back(key);
            // The note stays in the candidates file: the key has no room for it.
            s.title = c.candidate + ", " + key.second + " (candidate, not kept)";
            s.style = styles.style(c.candidate, key.second, true);
        }
        s.points.emplace_back(c.sah_over_sweep, c.build_ms);
        s.labels.push_back(point_label(c.triangles));
    }
    for (const auto& key : order) spec.series.push_back(std::move(by_key.at(key)));
    return draw_against_sah(spec, dir, "scale_front.png");
}

bool plot_scale_all(const std::string& dir) {
    const std::string kept = path_in(dir, "candidates.csv");
    const std::vector<CandidatePoint> candidates =
        std::filesystem::exists(kept) ? read_candidates(kept) : std::vector<CandidatePoint>{};
    const bool drawn = plot_scale(dir);
    plot_scale_frame_error(dir);  // false without gnuplot, or without SAH / sweep columns
    plot_scale_front(dir, candidates);
    return drawn;
}

}  // namespace reel
