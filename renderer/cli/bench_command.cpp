// `reel bench ...`: registers the benchmark subcommands (renderer/bench/ does the work).

#include "renderer/cli/bench_subcommands.h"
#include "renderer/cli/commands.h"

namespace reel {

void add_bench_command(CLI::App& app, int& exit_code) {
    auto* bench = app.add_subcommand(
        "bench", "Benchmarks: build and trace profiles, speed against error, the report");
    bench->require_subcommand(1);
    add_bench_scale_command(*bench, exit_code);
    add_bench_build_command(*bench, exit_code);
    add_bench_trace_command(*bench, exit_code);
    add_bench_error_command(*bench, exit_code);
    add_bench_report_command(*bench, exit_code);
}

}  // namespace reel
