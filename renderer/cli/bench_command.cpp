// `reel bench scale`: build time and SAH cost against triangle count, every builder side by
// side in one run (interleaved repetitions, so a noisy machine slows all builders alike).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "bvh/builder.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "renderer/cl/context.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/median.h"
#include "sequences/mesh_input.h"

namespace reel {
namespace {

struct ScaleOptions {
    std::string mesh = "builtin:sphere-field";
    std::vector<int> sizes = {1000, 10000, 100000, 1000000, 4000000};
    std::vector<std::string> builders = {"gpu", "binned-cpu", "sweep", "embree"};
    int repeat = 3;
    int sweep_limit = 1100000;  // sweep is the quality oracle, not a contender: skip it above
    std::string device = "any";
    std::string out;  // folder for scale.csv; none when empty
};

struct ScaleRow {
    int triangles = 0;
    std::string builder;
    std::vector<double> ms;
    BuildTimings last;
    double sah = 0;
    bool valid = false;
};

void run_scale(const ScaleOptions& o) {
    std::unique_ptr<ClContext> cl;
    if (std::find(o.builders.begin(), o.builders.end(), "gpu") != o.builders.end())
        cl = std::make_unique<ClContext>(parse_device_type(o.device));
    std::vector<ScaleRow> rows;
    std::printf("%10s  %-14s %10s %10s %9s %10s %9s %9s %6s\n", "triangles", "builder",
                "build_ms", "min_ms", "Mtris/s", "sah_cost", "sah/sweep", "t/embree", "valid");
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
            std::printf("%10d  %-14s %10.2f %10.2f %9.2f %10.3f %9s %9s %6s\n", row.triangles,
                        row.builder.c_str(), ms, *std::min_element(row.ms.begin(), row.ms.end()),
                        row.triangles / (ms * 1e3), row.sah,
                        sweep_sah > 0 ? std::to_string(row.sah / sweep_sah).substr(0, 6).c_str()
                                      : "-",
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
               "device_ms,large_ms,medium_ms,small_ms,levels,launches,valid,device\n";
        for (const ScaleRow& row : rows) {
            const double ms = median(row.ms);
            csv << o.mesh << ',' << row.triangles << ',' << row.builder << ',' << ms << ','
                << *std::min_element(row.ms.begin(), row.ms.end()) << ','
                << row.triangles / (ms * 1e3) << ',' << row.sah << ',' << row.last.device_ms
                << ',' << row.last.large_ms << ',' << row.last.medium_ms << ','
                << row.last.small_ms << ',' << row.last.levels << ',' << row.last.launches << ','
                << (row.valid ? 1 : 0) << ','
                << (row.builder == "gpu" && cl ? cl->device_description().name : "host") << '\n';
        }
        std::printf("wrote %s\n", path.c_str());
    }
    for (const ScaleRow& row : rows)
        if (!row.valid)
            throw Error("the " + row.builder + " BVH over " + std::to_string(row.triangles) +
                        " triangles is invalid");
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
    auto* bench = app.add_subcommand("bench", "Benchmarks: build time and quality of the builders");
    bench->require_subcommand(1);
    auto o = std::make_shared<ScaleOptions>();
    auto* scale = bench->add_subcommand(
        "scale", "Build time and SAH cost against triangle count, all builders side by side");
    scale->add_option("--mesh", o->mesh, "a builtin mesh with an n key")->capture_default_str();
    scale->add_option("--sizes", o->sizes, "triangle counts")->delimiter(',')->capture_default_str();
    scale->add_option("--builders", o->builders, "builders to compare")
        ->delimiter(',')
        ->check(CLI::IsMember(builder_names()))
        ->capture_default_str();
    scale->add_option("--repeat", o->repeat, "timed builds per builder after a warm-up")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    scale->add_option("--sweep-limit", o->sweep_limit, "skip sweep above this many triangles")
        ->capture_default_str();
    scale->add_option("--device", o->device, "device.type for the gpu builder")
        ->check(CLI::IsMember({"gpu", "cpu", "any"}))
        ->capture_default_str();
    scale->add_option("--out", o->out, "folder to write scale.csv into");
    scale->callback([o, &exit_code] {
        run_scale(*o);
        exit_code = 0;
    });
}

}  // namespace reel
