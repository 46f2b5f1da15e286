// twinlight info: what a scene holds once loaded: objects, triangles, world bounds, textures, the
// camera, the settings that follow the scene's size, and the loader's notes. It is how a scene
// file's `transform`, `floor` and `camera` are chosen for a model made elsewhere.
#include <cstdio>

#include "core/scene_io/scene_loader.hpp"
#include "core/shadows/cascades.hpp"
#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"

namespace twinlight::cli {
namespace {

struct InfoOptions {
  std::string scene = "builtin:default";
  bool allow_outside_files = false;
};

int run_info(const InfoOptions& o) {
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return report(scene.error());
  const core::Bounds b = core::scene_bounds(*scene);
  std::printf("scene %s\n", o.scene.c_str());
  std::printf("objects %zu meshes %zu triangles %zu textures %zu materials %zu\n",
              scene->objects.size(), scene->meshes.size(), scene->triangle_count(),
              scene->textures.size(), scene->materials.size());
  std::printf("bounds min %.4g %.4g %.4g max %.4g %.4g %.4g\n", b.min.x, b.min.y, b.min.z, b.max.x,
              b.max.y, b.max.z);
  const core::Camera& c = scene->camera;
  std::printf("camera position %.4g %.4g %.4g target %.4g %.4g %.4g fov %.4g near %.4g far %.4g\n",
              c.position.x, c.position.y, c.position.z, c.target.x, c.target.y, c.target.z,
              c.fov_y_deg, c.near, c.far);
  // The size-dependent settings as this scene resolves them, and where each came from.
  const core::RenderSettings& rs = scene->settings;
  const core::ShadowSettings shadows = core::resolve_shadow_settings({}, rs);
  const auto source = [](bool from_size, bool set) {
    return from_size ? "from the scene's size" : set ? "set" : "default";
  };
  std::printf("ssao radius %.4g (%s)\n", rs.ssao_radius,
              source(rs.ssao_radius_from_size, rs.ssao_radius != core::RenderSettings{}.ssao_radius));
  std::printf("shadows max_distance %.4g (%s)\n", shadows.max_distance,
              source(rs.shadow_max_distance_from_size, rs.shadow_max_distance > 0.0f));
  for (const core::Texture& t : scene->textures)
    std::printf("texture %s %dx%d\n", t.name.c_str(), t.width, t.height);
  for (const auto& [name, cam] : scene->cameras) std::printf("gltf camera %s\n", name.c_str());
  for (const std::string& n : scene->notes) std::printf("note %s\n", n.c_str());
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "print what a scene holds: objects, bounds, textures");
  cmd->add_option("--scene", o->scene, "scene")->capture_default_str();
  add_allow_outside_files(cmd, o->allow_outside_files);
  cmd->callback([o, exit_code] { *exit_code = run_info(*o); });
}

}  // namespace twinlight::cli
