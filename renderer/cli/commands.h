#pragma once
// One function per `reel` subcommand; each registers itself on the CLI11 app and sets
// exit_code from its callback. Errors propagate as exceptions to main().

#include <CLI/CLI.hpp>

namespace reel {

void add_devices_command(CLI::App& app, int& exit_code);
void add_bvh_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_info_command(CLI::App& app, int& exit_code);
void add_stats_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_golden_command(CLI::App& app, int& exit_code);
void add_preview_command(CLI::App& app, int& exit_code);

}  // namespace reel
