// twinlight: the command line. Subcommands in commands.hpp; errors are one line on stderr with
// exit 2 (bad input) or 3 (no usable GL context).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "platforms/apps/cli/commands.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

int main(int argc, char** argv) {
  CLI::App app{"twinlight: Toy Story 3 lighting on a modern and a fixed-function backend"};
  app.require_subcommand(1);
  int exit_code = 0;
  cli::add_render_command(app, &exit_code);
  cli::add_sh_command(app, &exit_code);
  cli::add_info_command(app, &exit_code);
  cli::add_bench_command(app, &exit_code);
  cli::add_pattern_command(app, &exit_code);
  cli::add_demo_command(app, &exit_code);
  cli::add_report_command(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "twinlight: %s (see twinlight --help)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "twinlight: internal error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
