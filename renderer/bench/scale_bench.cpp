#include "renderer/bench/scale_bench.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "bvh/builder.h"
#include "bvh/error.h"
#include "bvh/gpu_builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "renderer/bench/bytes_model.h"
#include "renderer/bench/csv_table.h"
#include "renderer/bench/device_limits.h"
#include "renderer/bench/plot.h"
#include "renderer/cl/context.h"
#include "renderer/cli/median.h"
#include "sequences/mesh_input.h"

namespace reel {
namespace {

struct ScaleRow {
    int triangles = 0;
    std::string builder;
    std::vector<double> ms;
    BuildTimings last;
    double sah = 0;
    double bytes = 0;  // modelled bytes moved per build (gpu only, renderer/bench/bytes_model.h)
    bool valid = false;
};

}  // namespace

void run_scale_bench(const ScaleOptions& o) {
    std::unique_ptr<ClContext> cl;
    if (std::find(o.builders.begin(), o.builders.end(), "gpu") != o.builders.end())
        cl = std::make_unique<ClContext>(parse_device_type(o.device));
    std::vector<ScaleRow> rows;
    std::printf("%10s  %-14s %10s %10s %9s %10s %9s %9s %6s\n", "triangles", "builder", "build_ms",
                "min_ms", "Mtris/s", "sah_cost", "sah/sweep", "t/embree", "valid");
    for (const int size : o.sizes) {
        const std::vector<Triangle> tris = load_triangles(o.mesh + ":n=" + std::to_string(size));
        std::vector<std::unique_ptr<Builder>> builders;
        std::vector<ScaleRow> size_rows;
        for (const std::string& name : o.builders) {
            if (name == "sweep" && size > o.sweep_limit) continue;
            builders.push_back(make_builder(name, BuildSettings{}, cl.get()));
            ScaleRow row;
            row.triangles = static_cast<int>(tris.size());
            row.builder = name;
            const Bvh bvh = builders.back()->build(tris);  // warm-up, and the BVH we judge
            row.sah = sah_cost(bvh, BuildSettings{});
            row.valid = validate(bvh, tris, BuildSettings{}).ok;
            if (const auto* gpu = dynamic_cast<const GpuBuilder*>(builders.back().get())) {
                row.bytes = estimate_build_traffic(static_cast<long long>(tris.size()),
                                                   static_cast<long long>(bvh.nodes.size()),
                                                   level_work(gpu->last_levels()), BuildSettings{})
                                .total_bytes;
            }
            size_rows.push_back(row);
        }
        for (int r = 0; r < o.repeat; ++r) {
            for (std::size_t b = 0; b < builders.size(); ++b) {
                builders[b]->build(tris);
                size_rows[b].ms.push_back(builders[b]->last_timings().total_ms);
                size_rows[b].last = builders[b]->last_timings();
            }
        }
        double sweep_sah = 0, embree_ms = 0;
        for (const ScaleRow& row : size_rows) {
            if (row.builder == "sweep") sweep_sah = row.sah;
            if (row.builder == "embree") embree_ms = median(row.ms);
        }
        for (const ScaleRow& row : size_rows) {
            const double ms = median(row.ms);
            std::printf(
                "%10d  %-14s %10.2f %10.2f %9.2f %10.3f %9s %9s %6s\n", row.triangles,
                row.builder.c_str(), ms, *std::min_element(row.ms.begin(), row.ms.end()),
                row.triangles / (ms * 1e3), row.sah,
                sweep_sah > 0 ? std::to_string(row.sah / sweep_sah).substr(0, 6).c_str() : "-",
                embree_ms > 0 ? std::to_string(ms / embree_ms).substr(0, 6).c_str() : "-",
                row.valid ? "yes" : "NO");
            rows.push_back(row);
        }
        std::fflush(stdout);
    }
    if (!o.out.empty()) {
        std::filesystem::create_directories(o.out);
        const std::string path = (std::filesystem::path(o.out) / "scale.csv").string();
        std::ofstream csv(path);
        if (!csv) throw Error(path + ": cannot write");
        csv << "mesh,triangles,builder,build_ms_median,build_ms_min,mtris_per_s,sah_cost,"
               "device_ms,large_ms,medium_ms,small_ms,levels,launches,valid,device,"
               "bytes_moved\n";
        for (const ScaleRow& row : rows) {
            const double ms = median(row.ms);
            csv << o.mesh << ',' << row.triangles << ',' << row.builder << ',' << ms << ','
                << *std::min_element(row.ms.begin(), row.ms.end()) << ','
                << row.triangles / (ms * 1e3) << ',' << row.sah << ',' << row.last.device_ms << ','
                << row.last.large_ms << ',' << row.last.medium_ms << ',' << row.last.small_ms << ','
                << row.last.levels << ',' << row.last.launches << ',' << (row.valid ? 1 : 0) << ','
                << (row.builder == "gpu" && cl ? cl->device_description().name : "host") << ','
                << row.bytes << '\n';
        }
        csv.close();  // complete on disk before scale.png reads it back
        if (!csv) throw Error(path + ": write failed");
        std::printf("wrote %s\n", path.c_str());
        // The floors of the gpu rows (bandwidth, launch latency) for `reel bench report`.
        if (cl) write_machine_csv(*cl, o.out);
        if (plot_scale(o.out))
            std::printf("wrote %s\n", (std::filesystem::path(o.out) / "scale.png").c_str());
    }
    for (const ScaleRow& row : rows)
        if (!row.valid)
            throw Error("the " + row.builder + " BVH over " + std::to_string(row.triangles) +
                        " triangles is invalid");
}

bool plot_scale(const std::string& dir) {
    const CsvTable t = CsvTable::read((std::filesystem::path(dir) / "scale.csv").string());
    PlotSpec spec;
    spec.title = "build time against triangle count";
    spec.x_label = "triangles";
    spec.y_label = "build ms (median)";
    spec.log_x = spec.log_y = true;
    std::map<std::string, PlotSeries> by_builder;
    for (std::size_t r = 0; r < t.row_count(); ++r) {
        PlotSeries& s = by_builder[t.cell(r, "builder")];
        s.title = t.cell(r, "builder");
        s.points.emplace_back(t.number(r, "triangles"), t.number(r, "build_ms_median"));
    }
    for (auto& [name, s] : by_builder) spec.series.push_back(std::move(s));
    return draw_plot(spec, (std::filesystem::path(dir) / "scale.png").string());
}

}  // namespace reel
