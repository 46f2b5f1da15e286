#include "platforms/apps/cli/common.hpp"

#include <cstdio>
#include <sstream>

#include "core/base/frame.hpp"

namespace twinlight::cli {

void add_session_options(CLI::App* cmd, SessionOptions& o) {
  cmd->add_option("--scene", o.scene, "builtin:NAME, FILE.scene.json, FILE.gltf or FILE.glb")
      ->capture_default_str();
  cmd->add_option("--backend", o.backend, "auto|modern|legacy|null")->capture_default_str();
  cmd->add_option("--platform", o.platform,
                  "auto|egl|osmesa (default: TWINLIGHT_PLATFORM, else auto)")
      ->capture_default_str();
  cmd->add_option("--size", o.size, "WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--ssao", o.ssao,
                  "vo|vo_plain|points|horizon|off (default: the scene's settings.ssao.method, else vo)");
  cmd->add_option("--legacy-batching", o.legacy_batching,
                  "on|off: merge static objects per cell and material into one display list "
                  "(legacy backend)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--legacy-one-pass", o.legacy_one_pass,
                  "on|off: light the main pass in one pass over the geometry (the draws no "
                  "ambient volume reaches), else the colour pass and the sun's pass (legacy "
                  "backend)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  add_allow_outside_files(cmd, o.allow_outside_files);
}

void apply_session_plan_options(const SessionOptions& o, core::PlanSettings& ps) {
  ps.legacy_batches.enabled = o.legacy_batching == "on";
  ps.legacy_one_pass = o.legacy_one_pass == "on";
}

void add_allow_outside_files(CLI::App* cmd, bool& allow) {
  cmd->add_flag("--allow-outside-files", allow,
                "let a scene's files (a glTF's buffers and images, an environment map) come "
                "from outside their own folder");
}

int report(const core::Error& e) {
  const std::string line = core::one_line(e.message);
  std::fprintf(stderr, "twinlight: %s\n", line.c_str());
  return exit_code(e.kind);
}

int exit_code(core::ErrorKind kind) {
  switch (kind) {
    case core::ErrorKind::kBadInput: return 2;
    case core::ErrorKind::kNoGl: return 3;
  }
  return 1;
}

core::Result<std::pair<int, int>> parse_size(const std::string& text) {
  // Digits only, each side at most 9 of them: no sign, no wrap-around past 32 bits.
  const size_t x = text.find_first_of("xX");
  const auto side = [&](std::string_view s) {
    return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == s.npos;
  };
  if (x == std::string::npos || !side(std::string_view(text).substr(0, x)) ||
      !side(std::string_view(text).substr(x + 1))) {
    const bool digits = x != std::string::npos && text.find_first_not_of("0123456789xX") == text.npos;
    return core::bad_input("--size '" + text + "': " +
                           (digits ? "each side must be 1..16384"
                                   : "expected WIDTHxHEIGHT, e.g. 640x480"));
  }
  const long long w = std::stoll(text.substr(0, x)), h = std::stoll(text.substr(x + 1));
  if (w < 1 || h < 1 || w > 16384 || h > 16384 || w * h > 64LL * 1024 * 1024) {
    return core::bad_input("--size '" + text +
                           "': each side must be 1..16384 and the frame at most 64 Mpixels");
  }
  return std::make_pair(int(w), int(h));
}

core::Result<core::AovSet> parse_aovs(const std::string& text) {
  core::AovSet set;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    const auto id = core::parse_aov(item);
    if (!id) return core::bad_input("--aov: '" + item + "' is not an AOV name");
    set.add(*id);
  }
  return set;
}

core::Result<platform::SessionDesc> parse_session(const SessionOptions& o) {
  platform::SessionDesc d;
  const auto backend = platform::parse_backend_choice(o.backend);
  if (!backend)
    return core::bad_input("--backend: '" + o.backend + "' is not auto, modern, legacy or null");
  const auto plat = platform::parse_platform_choice(o.platform);
  if (!plat)
    return core::bad_input("--platform/TWINLIGHT_PLATFORM: '" + o.platform +
                           "' is not auto, egl or osmesa");
  auto size = parse_size(o.size);
  if (!size) return size.error();
  d.backend = *backend;
  d.platform = *plat;
  d.width = size->first;
  d.height = size->second;
  return d;
}

void add_shadow_filter_option(CLI::App* cmd, std::string& filter) {
  cmd->add_option("--shadow-filter", filter,
                  "grid|rotated: the modern shadow mask's filter (default rotated)");
}

core::Result<core::ShadowFilter> parse_shadow_filter(const std::string& name,
                                                     core::BackendKind backend) {
  const core::ShadowFilter fallback = core::ShadowSettings{}.filter;
  if (name.empty()) return fallback;
  if (backend == core::BackendKind::kLegacy)
    return core::bad_input("--shadow-filter " + name +
                           ": the shadow mask is the modern backend's; legacy filters its sun "
                           "map in the fixed-function pass");
  if (name == "grid") return core::ShadowFilter::kGrid;
  if (name == "rotated") return core::ShadowFilter::kRotated;
  return core::bad_input("--shadow-filter '" + name + "': expected grid or rotated");
}

void add_submission_option(CLI::App* cmd, std::string& submission) {
  cmd->add_option("--submission", submission,
                  "multi-draw|per-draw: the modern backend's mesh draws, one indirect multi-draw "
                  "call a pass or a call an object (default multi-draw)");
}

core::Result<core::Submission> parse_submission(const std::string& name,
                                                core::BackendKind backend) {
  if (name.empty()) return core::PlanSettings{}.submission;
  if (backend == core::BackendKind::kLegacy)
    return core::bad_input("--submission " + name +
                           ": the modern backend's; legacy draws display lists (see "
                           "--legacy-batching)");
  if (name == "multi-draw") return core::Submission::kMultiDraw;
  if (name == "per-draw") return core::Submission::kPerDraw;
  return core::bad_input("--submission '" + name + "': expected multi-draw or per-draw");
}

void add_occlusion_option(CLI::App* cmd, std::string& occlusion) {
  cmd->add_option("--occlusion", occlusion,
                  "auto|queries|hiz|off: the modern backend's occlusion culling of the main "
                  "view, an occlusion query a draw, a Hi-Z pyramid tested in a compute pass, or "
                  "none; auto (the default) takes Hi-Z (queries with --submission per-draw) "
                  "where the main view draws at least " +
                      std::to_string(core::kAutoOcclusionDraws) + " objects, none below");
}

std::string_view occlusion_name(core::Occlusion o) {
  switch (o) {
    case core::Occlusion::kAuto: return "auto";
    case core::Occlusion::kQueries: return "queries";
    case core::Occlusion::kHiZ: return "hiz";
    case core::Occlusion::kOff: return "off";
  }
  return "?";
}

core::Result<core::Occlusion> parse_occlusion(const std::string& name, core::BackendKind backend,
                                              core::Submission submission) {
  if (name.empty() || name == "auto") return core::Occlusion::kAuto;  // resolved by plan_frame
  if (backend == core::BackendKind::kLegacy)
    return core::bad_input("--occlusion " + name +
                           ": the modern backend's; legacy culls by the CPU plan alone");
  core::Occlusion o;
  if (name == "queries") {
    o = core::Occlusion::kQueries;
  } else if (name == "hiz") {
    o = core::Occlusion::kHiZ;
  } else if (name == "off") {
    o = core::Occlusion::kOff;
  } else {
    return core::bad_input("--occlusion '" + name + "': expected auto, queries, hiz or off");
  }
  if (o == core::Occlusion::kHiZ && submission == core::Submission::kPerDraw)
    return core::bad_input(
        "--occlusion hiz writes the multi-draw commands: not with --submission per-draw");
  return o;
}

core::Result<core::SsaoMethod> parse_ssao(const std::string& mode) {
  if (const auto m = core::parse_ssao_method(mode)) return *m;
  return core::bad_input("--ssao '" + mode + "': expected vo, vo_plain, points, horizon or off");
}

core::Result<core::SsaoMethod> parse_ssao(const std::string& mode, core::SsaoMethod fallback) {
  if (mode.empty()) return fallback;
  if (const auto m = core::parse_ssao_method(mode)) return *m;
  return core::bad_input("--ssao '" + mode + "': expected vo, vo_plain, points, horizon or off");
}

}  // namespace twinlight::cli
