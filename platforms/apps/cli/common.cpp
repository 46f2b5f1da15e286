#include "platforms/cli/common.hpp"

#include <cstdio>
#include <sstream>

#include "core/frame.hpp"

namespace cli {

void add_session_options(CLI::App* cmd, SessionOptions& o) {
  cmd->add_option("--scene", o.scene, "builtin:NAME, FILE.scene.json, FILE.gltf or FILE.glb")
      ->capture_default_str();
  cmd->add_option("--backend", o.backend, "auto|modern|legacy")->capture_default_str();
  cmd->add_option("--platform", o.platform,
                  "auto|egl|osmesa (default: TWINLIGHT_PLATFORM, else auto)")
      ->capture_default_str();
  cmd->add_option("--size", o.size, "WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--ssao", o.ssao, "vo|points|horizon|off")->capture_default_str();
  add_allow_outside_files(cmd, o.allow_outside_files);
}

void add_allow_outside_files(CLI::App* cmd, bool& allow) {
  cmd->add_flag("--allow-outside-files", allow,
                "let a glTF's buffers and images come from outside its own folder");
}

int report(const core::Error& e) {
  std::string line = e.message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "twinlight: %s\n", line.c_str());
  return static_cast<int>(e.kind);
}

core::Result<std::pair<int, int>> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X')) {
    return core::bad_input("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 640x480");
  }
  if (w < 1 || h < 1 || w > 16384 || h > 16384 ||
      static_cast<long long>(w) * h > 64LL * 1024 * 1024) {
    return core::bad_input("--size '" + text +
                           "': each side must be 1..16384 and the frame at most 64 Mpixels");
  }
  return std::make_pair(w, h);
}

core::Result<std::vector<std::string>> parse_aovs(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    if (core::aov_channels(item) == 0)
      return core::bad_input("--aov: '" + item + "' is not an AOV name");
    names.push_back(item);
  }
  return names;
}

core::Result<core::SsaoMethod> parse_ssao(const std::string& mode) {
  if (mode == "off") return core::SsaoMethod::kOff;
  if (mode == "vo") return core::SsaoMethod::kVolumetric;
  if (mode == "points") return core::SsaoMethod::kPoints;
  if (mode == "horizon") return core::SsaoMethod::kHorizon;
  return core::bad_input("--ssao '" + mode + "': expected vo, points, horizon or off");
}

core::PlanTarget plan_target(const std::string& backend_name) {
  if (backend_name == "modern") return core::PlanTarget::kModern;
  if (backend_name == "legacy") return core::PlanTarget::kLegacy;
  return core::PlanTarget::kBoth;
}

}  // namespace cli
