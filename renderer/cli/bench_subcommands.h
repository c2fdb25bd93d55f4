#pragma once
// The `reel bench` subcommands: scale and build in bench_core_commands.cpp (also in the
// minimal reel-bench-gpu), the others in bench_subcommands.cpp.

#include <CLI/CLI.hpp>

namespace reel {

void add_bench_scale_command(CLI::App& bench, int& exit_code);
void add_bench_build_command(CLI::App& bench, int& exit_code);
void add_bench_trace_command(CLI::App& bench, int& exit_code);
void add_bench_error_command(CLI::App& bench, int& exit_code);
void add_bench_report_command(CLI::App& bench, int& exit_code);

}  // namespace reel
