// `reel bvh MESH`: build one BVH with a chosen builder, validate it, print its statistics.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bvh/builder.h"
#include "bvh/tree_hash.h"
#include "bvh/tree_stats.h"
#include "bvh/validate.h"
#include "kernels/host/context.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/device_options.h"
#include "renderer/util/median.h"
#include "sequences/mesh_input.h"

namespace reel {
namespace {

struct BvhOptions {
    std::string mesh;
    std::string builder = kDeviceBuilder;
    std::string device = "any";
    std::string platform;  // device.platform; empty: reel's order
    BuildSettings settings;
    int repeat = 5;
    bool json = false;
};

void run_bvh(const BvhOptions& o) {
    o.settings.validate();
    // The loader's warnings (a missing .mtl, glTF extensions reel ignores) go to stderr, each
    // once, as `reel render` prints them; stdout stays the report (or its JSON).
    std::vector<std::string> warnings;
    const std::vector<Triangle> triangles = load_triangles(o.mesh, 0.0, &warnings);
    std::set<std::string> said;
    for (const std::string& w : warnings)
        if (said.insert(w).second) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::unique_ptr<ClContext> cl;
    if (builder_needs_device(o.builder)) {
        cl = std::make_unique<ClContext>(DeviceRequest(parse_device_type(o.device), o.platform));
        if (!cl->warning().empty()) std::fprintf(stderr, "warning: %s\n", cl->warning().c_str());
    }
    const std::unique_ptr<Builder> builder = make_builder(o.builder, o.settings, cl.get());

    Bvh bvh = builder->build(triangles);  // warm-up: JIT, first-touch allocations
    std::vector<double> total, device;
    std::vector<BuildTimings> runs;
    for (int i = 0; i < o.repeat; ++i) {
        bvh = builder->build(triangles);
        runs.push_back(builder->last_timings());
        total.push_back(runs.back().total_ms);
    }
    // Stage figures come from the run whose total is the median one.
    const double build_ms = median(total);
    const BuildTimings& t = *std::min_element(runs.begin(), runs.end(), [&](auto& a, auto& b) {
        return std::abs(a.total_ms - build_ms) < std::abs(b.total_ms - build_ms);
    });
    const ValidationReport report = validate(bvh, triangles, o.settings);
    const TreeStats stats = tree_stats(bvh, o.settings);

    nlohmann::ordered_json j;
    j["mesh"] = o.mesh;
    j["builder"] = o.builder;
    if (cl) j["device"] = cl->device_description().name;
    j["bins"] = o.settings.bins;
    j["leaf_size"] = o.settings.leaf_size;
    j["triangles"] = stats.triangles;
    j["nodes"] = stats.nodes;
    j["leaves"] = stats.leaves;
    j["max_depth"] = stats.max_depth;
    j["max_leaf_tris"] = stats.max_leaf_tris;
    j["avg_leaf_tris"] = stats.avg_leaf_tris;
    j["sah_cost"] = stats.sah_cost;
    const TreeHashes hashes = tree_hashes(bvh);
    j["bytes_hash"] = to_hex(hashes.bytes);
    j["topology_hash"] = to_hex(hashes.topology);
    if (cl) j["correctly_rounded_divide"] = cl->device_description().correctly_rounded_divide_sqrt;
    j["repeats"] = o.repeat;
    j["build_ms"] = build_ms;
    j["mtris_per_s"] = build_ms > 0 ? stats.triangles / (build_ms * 1e3) : 0.0;
    if (cl) {
        j["device_ms"] = t.device_ms;
        j["large_ms"] = t.large_ms;
        j["medium_ms"] = t.medium_ms;
        j["small_ms"] = t.small_ms;
        j["bin_ms"] = t.bin_ms;
        j["split_ms"] = t.split_ms;
        j["partition_ms"] = t.partition_ms;
        j["other_ms"] = t.other_ms;
        j["levels"] = t.levels;
        j["launches"] = t.launches;
    }
    j["valid"] = report.ok;
    if (!report.ok) j["errors"] = report.errors;

    if (o.json) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        for (const auto& [key, value] : j.items())
            std::printf(
                "%-14s %s\n", key.c_str(),
                value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
    }
    if (!report.ok)
        throw Error(o.mesh + ": the " + o.builder + " BVH is invalid: " + report.errors.front());
}

}  // namespace

void add_bvh_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<BvhOptions>();
    auto* cmd = app.add_subcommand("bvh",
                                   "Build one BVH for a mesh, validate it and print its "
                                   "statistics");
    cmd->add_option("mesh", o->mesh,
                    "OBJ file, glTF file (its first frame) or builtin:<name>[:key=value,...]")
        ->required();
    cmd->add_option("--builder", o->builder,
                    "gpu, lbvh, binned-cpu, sweep, embree or embree-medium")
        ->capture_default_str()
        ->check(CLI::IsMember(builder_names()));
    cmd->add_option("--bins", o->settings.bins, "bins per axis (4..64)")->capture_default_str();
    cmd->add_option("--leaf", o->settings.leaf_size, "leaf size")->capture_default_str();
    cmd->add_option("--max-leaf", o->settings.max_leaf_size, "largest leaf SAH may keep")
        ->capture_default_str();
    cmd->add_option("--top-bins", o->settings.top_bins,
                    "bins per axis above --top-bins-threshold triangles")
        ->capture_default_str();
    cmd->add_option("--top-bins-threshold", o->settings.top_bins_threshold,
                    "nodes of more triangles bin with --top-bins")
        ->capture_default_str();
    cmd->add_option("--small-threshold", o->settings.small_threshold,
                    "nodes of fewer triangles are finished as whole subtrees")
        ->capture_default_str();
    cmd->add_option("--large-threshold", o->settings.large_threshold,
                    "nodes of more triangles take the large stage")
        ->capture_default_str();
    cmd->add_option("--repeat", o->repeat, "timed builds after one warm-up (median reported)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    add_device_options(cmd, o->device, o->platform, " for the gpu builder");
    cmd->add_flag("--json", o->json, "print JSON instead of aligned text");
    cmd->callback([o, &exit_code] {
        run_bvh(*o);
        exit_code = 0;
    });
}

}  // namespace reel
