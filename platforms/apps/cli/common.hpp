// common.hpp: what the subcommands share: the one-line error report, --size parsing, the AOV
// list, and loading a scene with its camera.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "core/frame_plan.hpp"
#include "core/ssao_plan.hpp"

namespace cli {

// The flags every GL subcommand shares: what to draw, on what, at what size.
struct SessionOptions {
  std::string scene = "builtin:default";
  std::string backend = "auto";
  std::string platform = "auto";
  std::string size = "640x480";
  std::string ssao = "off";
  bool allow_outside_files = false;  // a glTF's URIs may leave its folder (core::LoadOptions)
};
void add_session_options(CLI::App* cmd, SessionOptions& o);
// --allow-outside-files, shared by every command that loads a scene.
void add_allow_outside_files(CLI::App* cmd, bool& allow);

// Prints "twinlight: MESSAGE" on stderr and returns the exit code of the error's kind.
int report(const core::Error& e);
// "WxH" with each side in [1, 16384] and at most 64 Mpixels; anything else is an error.
core::Result<std::pair<int, int>> parse_size(const std::string& text);
// A comma-separated list of DESIGN.md AOV names.
core::Result<std::vector<std::string>> parse_aovs(const std::string& text);
// --ssao: vo (the talk's line integrals), its rivals points and horizon (core::SsaoMethod), or
// off.
core::Result<core::SsaoMethod> parse_ssao(const std::string& mode);
// What to plan for a backend by its name: only what it reads (core::PlanTarget).
core::PlanTarget plan_target(const std::string& backend_name);

}  // namespace cli
