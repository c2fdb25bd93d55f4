// The `reel` command line. This is the one place that catches: every error becomes a single
// `error: ...` line on stderr and exit code 1 (2 for usage errors).

#include <CLI/CLI.hpp>

#include "kernels/host/pocl_affinity.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/run_app.h"
#include "renderer/util/heap_tuning.h"

int main(int argc, char** argv) {
    reel::pin_pocl_workers_by_default();  // before any OpenCL call
    reel::keep_freed_memory_for_reuse();  // before the first frame's arrays
    CLI::App app{
        "reel: offline animation renderer. Per frame it rebuilds a binned-SAH BVH on an "
        "OpenCL device and traces Whitted shading there."};
    app.require_subcommand(1);
    app.set_version_flag("--version", REEL_VERSION);
    int exit_code = 0;
    reel::add_devices_command(app, exit_code);
    reel::add_bvh_command(app, exit_code);
    reel::add_bench_command(app, exit_code);
    reel::add_render_command(app, exit_code);
    reel::add_info_command(app, exit_code);
    reel::add_stats_command(app, exit_code);
    reel::add_compare_command(app, exit_code);
    reel::add_golden_command(app, exit_code);
    reel::add_preview_command(app, exit_code);
    return reel::run_app(app, argc, argv, exit_code);
}
