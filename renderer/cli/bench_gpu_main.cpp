// reel-bench-gpu: `reel bench scale` and `reel bench build` in a binary that links only the
// builder, the sequences and OpenCL (no OpenImageIO, yaml-cpp, Embree or TBB), so that it can
// be carried to a GPU machine that has no package registry (tests/gpu/bench-on-device.sh).
// Same options and outputs as `reel bench scale|build`; `reel bench report` runs here after.

#include <CLI/CLI.hpp>

#include "renderer/cli/bench_subcommands.h"
#include "renderer/cli/run_app.h"

int main(int argc, char** argv) {
    CLI::App app{"reel-bench-gpu: reel's build benchmarks (scale, build) without the renderer"};
    app.require_subcommand(1);
    int exit_code = 0;
    auto* bench = app.add_subcommand("bench", "Build benchmarks");
    bench->require_subcommand(1);
    reel::add_bench_scale_command(*bench, exit_code);
    reel::add_bench_build_command(*bench, exit_code);
    return reel::run_app(app, argc, argv, exit_code);
}
