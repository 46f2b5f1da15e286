// demo_script.cpp: the demo's scripted input (demo_script.hpp).
#include "platforms/apps/demo/demo_script.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace twinlight::demo {
namespace {

bool to_float(const std::string& s, float* out) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

core::Status check(const ScriptStep& s) {
  const auto bad = [&](const std::string& why) {
    return core::bad_input("--script: '" + s.command + "': " + why);
  };
  const size_t n = s.args.size();
  float f = 0;
  if (s.command == "wait") {
    if (n != 1 || !to_float(s.args[0], &f) || f < 0 || f > 100000 || f != std::floor(f))
      return bad("expected a frame count");
  } else if (s.command == "backend") {
    if (n != 1 || (s.args[0] != "modern" && s.args[0] != "legacy" && s.args[0] != "tab"))
      return bad("expected modern, legacy or tab");
  } else if (s.command == "rig") {
    if (n != 1 || !to_float(s.args[0], &f) || f < 1 || f > kRigCount || f != std::floor(f))
      return bad("expected 1..4");
  } else if (s.command == "axis") {
    if (n != 6 || (s.args[0] != "light" && s.args[0] != "dark") || axis_from_name(s.args[1]) < 0)
      return bad("expected light|dark +x|-x|+y|-y|+z|-z R G B INTENSITY");
    for (size_t i = 2; i < 6; ++i) {
      if (!to_float(s.args[i], &f)) return bad("'" + s.args[i] + "' is not a number");
    }
  } else if (s.command == "toggle") {
    if (n != 2 || (s.args[1] != "on" && s.args[1] != "off")) return bad("expected NAME on|off");
  } else if (s.command == "fly") {
    if (n != 3) return bad("expected RIGHT UP FORWARD");
    for (const std::string& a : s.args) {
      if (!to_float(a, &f)) return bad("'" + a + "' is not a number");
    }
  } else if (s.command == "panel") {
    if (n != 1 || (s.args[0] != "on" && s.args[0] != "off")) return bad("expected on|off");
  } else if (s.command == "shot") {
    if (n != 1) return bad("expected a file name");
  } else if (s.command == "quit") {
    if (n != 0) return bad("takes no argument");
  } else {
    return bad("unknown command");
  }
  return {};
}

}  // namespace

core::Result<std::vector<ScriptStep>> parse_script(const std::string& text) {
  std::vector<ScriptStep> steps;
  std::string normalised = text;
  for (char& c : normalised) {
    if (c == '\n') c = ';';
  }
  std::stringstream all(normalised);
  for (std::string item; std::getline(all, item, ';');) {
    std::stringstream words(item);
    ScriptStep step;
    if (!(words >> step.command)) continue;
    for (std::string w; words >> w;) step.args.push_back(w);
    if (auto r = check(step); !r) return r.error();
    steps.push_back(std::move(step));
  }
  return steps;
}

bool apply_state_step(const ScriptStep& s, DemoState& state, double now_s) {
  if (s.command == "rig") {
    state.select_rig(std::atoi(s.args[0].c_str()) - 1, now_s);
  } else if (s.command == "axis") {
    AxisEdit e;
    e.color = {std::strtof(s.args[2].c_str(), nullptr), std::strtof(s.args[3].c_str(), nullptr),
               std::strtof(s.args[4].c_str(), nullptr)};
    e.intensity = std::strtof(s.args[5].c_str(), nullptr);
    state.set_axis(s.args[0] == "light" ? RigSide::kLight : RigSide::kDark,
                   axis_from_name(s.args[1]), e);
  } else if (s.command == "toggle") {
    state.set_toggle(s.args[0], s.args[1] == "on");
  } else if (s.command == "fly") {
    state.fly({std::strtof(s.args[0].c_str(), nullptr), std::strtof(s.args[1].c_str(), nullptr),
               std::strtof(s.args[2].c_str(), nullptr)},
              0.0f, 0.0f);
  } else {
    return false;
  }
  return true;
}

}  // namespace twinlight::demo
