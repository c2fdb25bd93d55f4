// `reel bench scale|build`: the CLI glue of the benchmarks that need only the builder, the
// sequences and OpenCL. Shared by `reel` and the minimal `reel-bench-gpu` (bench_gpu_main.cpp).

#include <memory>

#include "bvh/builder.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/scale_bench.h"
#include "renderer/cli/bench_subcommands.h"

namespace reel {

void add_bench_scale_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<ScaleOptions>();
    auto* scale = bench.add_subcommand(
        "scale", "Build time and SAH cost against triangle count, all builders side by side");
    scale->add_option("--mesh", o->mesh, "the procedural mesh: a builtin with an n key")
        ->capture_default_str();
    scale->add_option("--sizes", o->sizes, "triangle counts of the procedural mesh")
        ->delimiter(',')
        ->capture_default_str();
    scale->add_option("--files", o->files,
                      "mesh files (.obj, .gltf, .glb; first frame), each one more point at its "
                      "own triangle count");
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
        run_scale_bench(*o);
        exit_code = 0;
    });
}

void add_bench_build_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<BuildBenchOptions>();
    auto* cmd = bench.add_subcommand(
        "build", "Per-frame device build profile: stages, kernels, launches, bytes, SAH, floors");
    cmd->add_option("scene", o->scene, "scene spec (builtin:..., .gltf/.glb, OBJ pattern)")
        ->required();
    cmd->add_option("--frames", o->frames, "frame range A-B (inclusive); default: all frames");
    cmd->add_option("--fps", o->fps, "frames per second (frame f is at f / fps s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--repeat", o->repeat, "timed builds per frame after a warm-up")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--bins", o->settings.bins, "bvh.bins")->capture_default_str();
    cmd->add_option("--leaf", o->settings.leaf_size, "bvh.leaf_size")->capture_default_str();
    cmd->add_option("--device", o->device, "device.type")
        ->check(CLI::IsMember({"gpu", "cpu", "any"}))
        ->capture_default_str();
    cmd->add_option("--out", o->out,
                    "folder for build.csv, build_levels.csv, machine.csv, "
                    "build.png")
        ->capture_default_str();
    cmd->callback([o, &exit_code] {
        run_build_bench(*o);
        exit_code = 0;
    });
}

}  // namespace reel
