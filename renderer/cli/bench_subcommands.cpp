// `reel bench trace|error|report`: the CLI glue over renderer/bench/ for the commands that
// need the renderer (OpenImageIO, the tracers). scale and build: bench_core_commands.cpp.

#include "renderer/cli/bench_subcommands.h"

#include <cstdio>
#include <memory>

#include "bvh/builder.h"
#include "renderer/bench/report.h"
#include "renderer/bench/speed_error.h"
#include "renderer/bench/trace_bench.h"
#include "renderer/cli/device_options.h"

namespace reel {

void add_bench_trace_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<TraceBenchOptions>();
    auto* cmd = bench.add_subcommand(
        "trace", "Mrays/s per ray kind, each builder's BVH traced, Embree rtcIntersect1 anchor");
    cmd->add_option("--scenes", o->scenes,
                    "scene specs, first frame of each; ';'-separated, space-separated or "
                    "repeated")
        ->delimiter(';')
        ->capture_default_str();
    cmd->add_option("--builders", o->builders, "builders whose BVH is traced")
        ->delimiter(',')
        ->check(CLI::IsMember(builder_names()))
        ->capture_default_str();
    cmd->add_option("--width", o->width, "image width")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--height", o->height, "image height")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--spp", o->spp, "samples per pixel")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--max-depth", o->max_depth, "bounces of the full configuration")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    cmd->add_option("--repeat", o->repeat, "timed traces per configuration after a warm-up")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--anchor-threads", o->anchor_threads, "std::threads of the Embree anchor")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    add_device_options(cmd, o->device, o->platform);
    cmd->add_option("--out", o->out, "folder for trace.csv, trace_builders.csv, machine.csv")
        ->capture_default_str();
    cmd->callback([o, &exit_code] {
        run_trace_bench(*o);
        exit_code = 0;
    });
}

void add_bench_error_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<SpeedErrorOptions>();
    auto* cmd = bench.add_subcommand(
        "error", "Speed against error: BVH bins x leaf size, and spp / float vs double images");
    cmd->add_option("--bvh-scene", o->bvh_scene, "scene of the BVH settings sweep")
        ->capture_default_str();
    cmd->add_option("--bins", o->bins, "bvh.bins values (top_bins set equal)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--leaf-sizes", o->leaf_sizes, "bvh.leaf_size values")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--image-scene", o->image_scene, "scene of the image-error sweep")
        ->capture_default_str();
    cmd->add_option("--spp", o->spp, "spp values")->delimiter(',')->capture_default_str();
    cmd->add_option("--image-width", o->image_width, "image-error width")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--image-height", o->image_height, "image-error height")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--reference-spp", o->reference_spp, "spp of the double reference")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--repeat", o->repeat, "timed runs per setting after a warm-up")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    add_device_options(cmd, o->device, o->platform);
    cmd->add_option("--out", o->out, "output folder")->capture_default_str();
    cmd->callback([o, &exit_code] {
        run_speed_error_bench(*o);
        exit_code = 0;
    });
}

void add_bench_report_command(CLI::App& bench, int& exit_code) {
    auto dir = std::make_shared<std::string>();
    auto* cmd = bench.add_subcommand(
        "report", "report.md (tables, floors, linked PNG plots) from the CSVs in OUTDIR");
    cmd->add_option("outdir", *dir, "folder the other bench commands wrote into")->required();
    cmd->callback([dir, &exit_code] {
        std::printf("wrote %s\n", write_report(*dir).c_str());
        exit_code = 0;
    });
}

}  // namespace reel
