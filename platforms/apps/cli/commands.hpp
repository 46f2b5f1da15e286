// commands.hpp: the `twinlight` subcommands. Each registers its flags on the CLI11 app and runs
// in the callback, leaving its exit code: 0, 2 for bad input, 3 when no usable GL context exists.
#pragma once

#include <CLI/CLI.hpp>

namespace twinlight::cli {

void add_render_command(CLI::App& app, int* exit_code);
void add_sh_command(CLI::App& app, int* exit_code);
void add_info_command(CLI::App& app, int* exit_code);
void add_bench_command(CLI::App& app, int* exit_code);
void add_pattern_command(CLI::App& app, int* exit_code);
void add_demo_command(CLI::App& app, int* exit_code);
void add_report_command(CLI::App& app, int* exit_code);

}  // namespace twinlight::cli
