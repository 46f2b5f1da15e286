// No growth: 2,000 frames on each backend with the camera orbiting and the light rig blending
// toward another preset every frame; resident memory after frame 200 and after frame 2,000 agree
// within 2 %. Frame 200 is the reference because by then every GL object and llvmpipe's shader
// variants exist; growth after it is a leak of ours (or of the driver's, which we would report).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/sh/rig_presets.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

// Small, with a legacy shadow map that fits one framebuffer tile: memory, not pixels, is the point;
// every pass (shadows, drop shadow, volumes, readback) still runs each frame.
constexpr int kW = 256, kH = 256;
constexpr int kFrames = 2000, kSettle = 200;

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void soak(const std::string& backend, const std::string& platform) {
  platform::Session s = open_or_fail(backend, platform, kW, kH);
  ASSERT_TRUE(s.backend);
  const core::Scene& scene = default_scene();
  const core::RigDesc* night = core::find_rig_preset("night");
  ASSERT_NE(night, nullptr);
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.light_blend.target = night;
  ps.legacy_shadow.resolution = 256;
  double at_settle = 0.0;
  for (int f = 1; f <= kFrames; ++f) {
    core::Camera cam = scene.camera;
    const float a = 0.002f * float(f);  // a slow orbit about the target
    const glm::vec3 off = cam.position - cam.target;
    cam.position = cam.target + glm::vec3(std::cos(a) * off.x + std::sin(a) * off.z, off.y,
                                          -std::sin(a) * off.x + std::cos(a) * off.z);
    ps.light_blend.t = 0.5f + 0.5f * std::sin(0.01f * float(f));
    const core::FramePlan plan = core::plan_frame(scene, cam, ps);
    // Every 50th frame also reads AOVs back, so that path is soaked too.
    const std::vector<std::string> aovs =
        f % 50 == 0 ? std::vector<std::string>{"ambient", "depth"} : std::vector<std::string>{};
    const core::Frame frame = render_or_fail(s, plan, aovs);
    if (frame.color.empty()) return;  // render_or_fail has failed the test
    if (f == kSettle) at_settle = resident_mib();
  }
  const double at_end = resident_mib();
  const double growth = (at_end - at_settle) / at_settle;
  std::printf(
      "[soak %s/%s %dx%d] RSS after frame %d: %.1f MiB, after frame %d: %.1f MiB (%+.2f%%)\n",
      backend.c_str(), platform.c_str(), kW, kH, kSettle, at_settle, kFrames, at_end,
      100.0 * growth);
  EXPECT_LE(std::abs(growth), 0.02);
}

TEST(Soak, modern_backend_memory_is_flat_over_2000_frames) {
  soak("modern", "egl");
}

TEST(Soak, legacy_backend_memory_is_flat_over_2000_frames) {
  soak("legacy", "osmesa");
}

}  // namespace
