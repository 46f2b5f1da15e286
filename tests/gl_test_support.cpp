#include "gl_test_support.hpp"

#include <array>
#include <cstdio>

#include "core/scene_io/builtin_scene.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace testing_gl {

platform::Session open_or_fail(const std::string& backend, const std::string& platform, int w,
                               int h) {
  const auto b = platform::parse_backend_choice(backend);
  const auto p = platform::parse_platform_choice(platform);
  if (!b || !p) {
    ADD_FAILURE() << "no such backend or platform: " << backend << " on " << platform;
    return {};
  }
  auto s = platform::open_session({*b, *p, w, h});
  if (!s) {
    ADD_FAILURE() << "no " << backend << " context on " << platform << ": " << s.error().message;
    return {};
  }
  std::printf("[context] %s\n", s->reason.c_str());
  return std::move(*s);
}

const core::Scene& default_scene() {
  static const core::Scene scene = core::make_builtin_scene("default").value();
  return scene;
}

core::FramePlan plan_for(const core::Scene& scene, int w, int h) {
  core::PlanSettings ps;
  ps.width = w;
  ps.height = h;
  return core::plan_frame(scene, scene.camera, ps);
}

core::Frame render_or_fail(platform::Session& s, const core::FramePlan& plan,
                           const std::vector<std::string>& aovs) {
  if (!s.backend) {
    ADD_FAILURE() << "no backend";
    return {};
  }
  core::FrameRequest req;
  for (const std::string& name : aovs) {
    const auto id = core::parse_aov(name);
    if (!id) {
      ADD_FAILURE() << "no AOV named " << name;
      return {};
    }
    req.aovs.add(*id);
  }
  auto f = s.backend->render(plan, req);
  if (!f) {
    ADD_FAILURE() << s.backend->name() << ": " << f.error().message;
    return {};
  }
  return std::move(*f);
}

int run_cli(const std::string& args, std::string* output, const std::string& env) {
  const std::string cmd = env + (env.empty() ? "" : " ") + TWINLIGHT_BINARY + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> buf;
  output->clear();
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) output->append(buf.data(), n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

glm::vec3 rgb_at(const core::Aov& aov, int w, int x, int y) {
  const size_t i = (static_cast<size_t>(y) * w + x) * aov.channels;
  return {aov.data[i], aov.data[i + 1], aov.data[i + 2]};
}

}  // namespace testing_gl
