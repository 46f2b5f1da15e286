// render_png OUT.png [modern|legacy|auto]: builtin:default, rendered on the chosen backend.
#include <cstdio>
#include <string>

#include <twinlight/twinlight.hpp>

namespace tl = twinlight;

int fail(const tl::core::Error& e) {
  std::fprintf(stderr, "render_png: %s\n", e.message.c_str());
  return e.kind == tl::core::ErrorKind::kNoGl ? 3 : 2;
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: render_png OUT.png [modern|legacy|auto]\n");
    return 2;
  }
  const auto backend = tl::platform::parse_backend_choice(argc == 3 ? argv[2] : "auto");
  if (!backend) return fail(tl::core::bad_input(std::string("no backend named ") + argv[2]));

  auto scene = tl::core::load_scene("builtin:default");
  if (!scene) return fail(scene.error());
  tl::platform::SessionDesc desc;
  desc.backend = *backend;
  auto session = tl::platform::open_session(desc);
  if (!session) return fail(session.error());

  tl::core::PlanSettings ps;  // 640x480
  ps.target = tl::core::plan_target(session->backend->kind());
  const tl::core::FramePlan plan = tl::core::plan_frame(*scene, scene->camera, ps);
  tl::core::FrameRequest req;
  req.aovs = {tl::core::AovId::kDepth};
  auto frame = session->backend->render(plan, req);
  if (!frame) return fail(frame.error());

  if (auto w = tl::core::write_png_rgba8(argv[1], frame->width, frame->height, frame->color); !w)
    return fail(w.error());
  const auto& depth = frame->aovs.at(tl::core::AovId::kDepth).data;
  const float centre = depth[size_t(frame->height / 2) * frame->width + frame->width / 2];
  std::printf("render_png: %s, %dx%d on %s, depth at the centre %.2f m\n", argv[1], frame->width,
              frame->height, session->reason.c_str(), centre);
  return 0;
}
