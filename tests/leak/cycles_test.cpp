// No leaks: 200 create / render / destroy cycles of each backend on its platform, in a binary
// linked with LeakSanitizer (-fsanitize=leak: the runtime replaces malloc for the whole process,
// Mesa included, so no instrumented rebuild is needed). LeakSanitizer runs at exit and turns a
// leak into a non-zero exit, which fails the ctest; the test also prints what each cycle did.
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "platforms/context/session.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

constexpr int kCycles = 200;
constexpr int kW = 64, kH = 64;

void cycles(const std::string& backend, const std::string& platform) {
  auto scene = core::make_builtin_scene("default");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.legacy_shadow.resolution = 64;  // one framebuffer tile: the cycle, not the map, is tested
  ps.ssao = backend == "modern" ? core::SsaoMethod::kVolumetric : core::SsaoMethod::kOff;
  const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
  core::FrameRequest req;
  req.aovs = {core::AovId::kAmbient, core::AovId::kDepth};
  size_t pixels = 0;
  for (int i = 0; i < kCycles; ++i) {
    auto session = platform::open_session({*platform::parse_backend_choice(backend),
                                           *platform::parse_platform_choice(platform), kW, kH});
    ASSERT_TRUE(session.ok()) << session.error().message;
    auto frame = session->backend->render(plan, req);
    ASSERT_TRUE(frame.ok()) << "cycle " << i << ": " << frame.error().message;
    pixels += frame->color.size() / 4;
  }
  std::printf("[cycles %s/%s] %d create/render/destroy cycles, %zu pixels read back\n",
              backend.c_str(), platform.c_str(), kCycles, pixels);
  EXPECT_EQ(pixels, size_t(kCycles) * kW * kH);
}

TEST(Cycles, modern_on_egl_200_times) {
  cycles("modern", "egl");
}

TEST(Cycles, legacy_on_osmesa_200_times) {
  cycles("legacy", "osmesa");
}

}  // namespace
