#include "platforms/apps/cli/bench_session.hpp"

#include <cstdio>
#include <string>

#include "core/scene_io/scene_loader.hpp"

namespace twinlight::cli {

core::Result<BenchSession> open_bench_session(const SessionOptions& o, int frames,
                                              const char* modern_only, bool camera_path) {
  BenchSession b;
  auto desc = parse_session(o);
  if (!desc) return desc.error();
  b.size = {desc->width, desc->height};
  if (frames < 1 || frames > 100000) return core::bad_input("--frames must be 1..100000");
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return scene.error();
  if (camera_path && scene->camera_path.empty())
    return core::bad_input("--path: " + o.scene + " has no camera_path (a scene file key)");
  auto ssao = parse_ssao(o.ssao, scene->settings.ssao_method);
  if (!ssao) return ssao.error();
  b.ssao = *ssao;
  b.scene = std::move(*scene);
  auto session = platform::open_session(*desc);
  if (!session) return session.error();
  if (modern_only && session->backend->kind() != core::BackendKind::kModern)
    return core::bad_input(modern_only);
  b.session = std::move(*session);
  std::printf("twinlight: backend %s\n", b.session.reason.c_str());
  return b;
}

}  // namespace twinlight::cli
