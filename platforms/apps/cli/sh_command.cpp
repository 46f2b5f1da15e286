// twinlight sh: a rig's ambient for given world-space normals, one line "x y z r g b" each.
#include <cstdio>

#include "core/sh/rig.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"

namespace twinlight::cli {
namespace {

struct ShOptions {
  std::string scene = "builtin:default";
  std::string rig = "light";
  std::vector<std::string> normals;
  bool allow_outside_files = false;
};

core::Result<glm::vec3> parse_normal(const std::string& text) {
  glm::vec3 n;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &n.x, &n.y, &n.z, &extra) != 3 ||
      !std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z) || glm::length(n) < 1e-6f) {
    return core::bad_input("--normal '" + text +
                           "': expected three finite numbers x,y,z, not all zero");
  }
  return glm::normalize(n);
}

int run_sh(const ShOptions& o) {
  if (o.rig != "light" && o.rig != "dark")
    return report(core::bad_input("--rig '" + o.rig + "': expected light or dark"));
  std::vector<glm::vec3> normals;
  for (const std::string& t : o.normals) {
    auto n = parse_normal(t);
    if (!n) return report(n.error());
    normals.push_back(*n);
  }
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return report(scene.error());
  const core::Sh9 light = core::rig_to_sh(scene->light_rig);
  const core::Sh4 dark = core::sh_truncate4(core::rig_to_sh(scene->dark_rig));
  for (const glm::vec3& n : normals) {
    const glm::vec3 a = o.rig == "light" ? core::sh_eval(light, n) : core::sh_eval(dark, n);
    std::printf("%.6f %.6f %.6f %.6f %.6f %.6f\n", n.x, n.y, n.z, a.r, a.g, a.b);
  }
  return 0;
}

}  // namespace

void add_sh_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ShOptions>();
  CLI::App* cmd = app.add_subcommand("sh", "print a rig's SH ambient per normal: x y z r g b");
  cmd->add_option("--scene", o->scene, "scene")->capture_default_str();
  cmd->add_option("--rig", o->rig, "light|dark (dark: its first 4 coefficients)")
      ->capture_default_str();
  cmd->add_option("--normal", o->normals, "x,y,z (repeatable)")->required();
  add_allow_outside_files(cmd, o->allow_outside_files);
  cmd->callback([o, exit_code] { *exit_code = run_sh(*o); });
}

}  // namespace twinlight::cli
