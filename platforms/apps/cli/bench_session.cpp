#include "platforms/cli/bench_session.hpp"

#include <cstdio>
#include <string>

#include "core/scene_loader.hpp"

namespace cli {

core::Result<BenchSession> open_bench_session(const SessionOptions& o, int frames,
                                              const char* modern_only) {
  BenchSession b;
  auto size = parse_size(o.size);
  if (!size) return size.error();
  b.size = *size;
  if (frames < 1 || frames > 100000) return core::bad_input("--frames must be 1..100000");
  auto ssao = parse_ssao(o.ssao);
  if (!ssao) return ssao.error();
  b.ssao = *ssao;
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return scene.error();
  b.scene = std::move(*scene);
  auto session = platform::open_session({o.backend, o.platform, b.size.first, b.size.second});
  if (!session) return session.error();
  if (modern_only && session->backend->name() != std::string("modern"))
    return core::bad_input(modern_only);
  b.session = std::move(*session);
  std::printf("twinlight: backend %s\n", b.session.reason.c_str());
  return b;
}

}  // namespace cli
