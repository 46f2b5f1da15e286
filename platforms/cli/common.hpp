// common.hpp: what the subcommands share: the one-line error report, --size parsing, the AOV
// list, and loading a scene with its camera.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.hpp"

namespace cli {

// The flags every GL subcommand shares: what to draw, on what, at what size.
struct SessionOptions {
  std::string scene = "builtin:default";
  std::string backend = "auto";
  std::string platform = "auto";
  std::string size = "640x480";
  std::string ssao = "off";
};
void add_session_options(CLI::App* cmd, SessionOptions& o);

// Prints "twinlight: MESSAGE" on stderr and returns the exit code of the error's kind.
int report(const core::Error& e);
// "WxH" with each side in [1, 16384] and at most 64 Mpixels; anything else is an error.
core::Result<std::pair<int, int>> parse_size(const std::string& text);
// A comma-separated list of DESIGN.md AOV names.
core::Result<std::vector<std::string>> parse_aovs(const std::string& text);
// --ssao: the spine has no SSAO yet, so only "off" is accepted, and the rest says so.
core::Result<bool> check_ssao(const std::string& mode);

}  // namespace cli
