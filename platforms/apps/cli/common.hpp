// common.hpp: what the subcommands share: the one-line error report, --size parsing, the AOV
// list, and loading a scene with its camera.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/base/error.hpp"
#include "core/plan/backend.hpp"
#include "core/shadows/pcf_pattern.hpp"
#include "core/base/aov.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/ssao/ssao_plan.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {

// The flags every GL subcommand shares: what to draw, on what, at what size.
struct SessionOptions {
  std::string scene = "builtin:default";
  std::string backend = "auto";  // parsed once by parse_session
  std::string platform = "auto";
  std::string size = "640x480";
  std::string ssao;  // empty: the scene's settings.ssao.method (vo unless it says otherwise)
  bool allow_outside_files = false;  // a glTF's URIs may leave its folder (core::LoadOptions)
  // on|off: core::PlanSettings::legacy_batches.enabled (the legacy path's merged static draws).
  std::string legacy_batching = "on";
  // on|off: core::PlanSettings::legacy_one_pass (the legacy main pass lit in one pass).
  std::string legacy_one_pass = "on";
};
void add_session_options(CLI::App* cmd, SessionOptions& o);
// The plan settings the session flags set (--legacy-batching, --legacy-one-pass).
void apply_session_plan_options(const SessionOptions& o, core::PlanSettings& ps);
// --allow-outside-files, shared by every command that loads a scene.
void add_allow_outside_files(CLI::App* cmd, bool& allow);

// The exit codes: 0 done, 2 bad input, 3 no usable GL context.
int exit_code(core::ErrorKind kind);
// Prints "twinlight: MESSAGE" on stderr and returns the exit code of the error's kind.
int report(const core::Error& e);
// "WxH" with each side in [1, 16384] and at most 64 Mpixels; anything else is an error.
core::Result<std::pair<int, int>> parse_size(const std::string& text);
// A comma-separated list of AOV names (docs/aovs.md).
core::Result<core::AovSet> parse_aovs(const std::string& text);
// --backend, --platform and --size into what open_session takes.
core::Result<platform::SessionDesc> parse_session(const SessionOptions& o);
// --ssao: vo (the talk's line integrals), its rivals points and horizon (core::SsaoMethod), or
// off.
// Empty (the flag not given): `fallback`, the scene's settings.ssao.method.
core::Result<core::SsaoMethod> parse_ssao(const std::string& mode, core::SsaoMethod fallback);
// A method that must be named: vo, vo_plain, points, horizon or off.
core::Result<core::SsaoMethod> parse_ssao(const std::string& mode);
// --shadow-filter: grid or rotated, the modern shadow mask's filter (core/shadows/pcf_pattern.hpp).
// Empty: core's default. Refused on a backend without the mask (legacy), not ignored.
void add_shadow_filter_option(CLI::App* cmd, std::string& filter);
core::Result<core::ShadowFilter> parse_shadow_filter(const std::string& name,
                                                     core::BackendKind backend);

// --submission: multi-draw or per-draw, how the modern backend submits its mesh draws
// (core::Submission). Empty: core's default. Refused on the legacy backend, not ignored.
void add_submission_option(CLI::App* cmd, std::string& submission);
core::Result<core::Submission> parse_submission(const std::string& name,
                                                core::BackendKind backend);

// --occlusion: queries, hiz or off, how the modern backend leaves out main-view draws hidden
// behind the depth pre-pass (core::Occlusion). Empty: core's default. Refused on the legacy
// backend, and hiz with --submission per-draw (it writes the multi-draw commands).
void add_occlusion_option(CLI::App* cmd, std::string& occlusion);
core::Result<core::Occlusion> parse_occlusion(const std::string& name, core::BackendKind backend,
                                              core::Submission submission);
std::string_view occlusion_name(core::Occlusion o);

}  // namespace twinlight::cli
