// Temporal stability: a slow camera turn, 30 frames 0.5 degrees apart; the mean
// absolute frame-to-frame change of `ao` on static geometry, each pixel reprojected into the
// previous frame through its world position. The talk claims line integrals change smoothly where
// binary point samples pop; this prints both and checks the claim's direction.
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 256, kH = 192;

double mean_change(core::SsaoMethod method) {
  core::Scene s = default_scene();
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.ssao = method;
  core::FramePlan prev_plan;
  core::Frame prev;
  double sum = 0;
  size_t n = 0;
  const glm::vec3 eye = s.camera.position, look = s.camera.target - s.camera.position;
  for (int k = 0; k < 30; ++k) {
    const glm::mat4 turn = glm::rotate(glm::mat4(1), glm::radians(0.5f * k), glm::vec3(0, 1, 0));
    s.camera.target = eye + glm::vec3(turn * glm::vec4(look, 0));
    const core::FramePlan plan = core::plan_frame(s, s.camera, ps);
    core::Frame f = render_or_fail(session, plan, {"ao", "depth"});
    if (k > 0) {
      const glm::mat4 inv_view = glm::inverse(plan.view);
      for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
          const float z = f.aovs.at(core::AovId::kDepth).data[y * kW + x];
          if (z <= 0) continue;
          const glm::vec4 v = plan.inverse_projection *
                              glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
          const glm::vec3 dir = glm::vec3(v) / v.w;
          const glm::vec4 world = inv_view * glm::vec4(dir * (z / -dir.z), 1);
          const glm::vec4 clip = prev_plan.view_projection * world;  // into the previous frame
          const float px = (clip.x / clip.w * 0.5f + 0.5f) * kW,
                      py = (0.5f - clip.y / clip.w * 0.5f) * kH;
          const int ix = int(px), iy = int(py);
          if (ix < 0 || iy < 0 || ix >= kW || iy >= kH) continue;
          const float z_prev = prev.aovs.at(core::AovId::kDepth).data[iy * kW + ix];
          const float z_expect = -(prev_plan.view * world).z;
          if (std::abs(z_prev - z_expect) > 0.01f * z_expect) continue;  // disoccluded
          sum += std::abs(f.aovs.at(core::AovId::kAo).data[y * kW + x] - prev.aovs.at(core::AovId::kAo).data[iy * kW + ix]);
          ++n;
        }
      }
    }
    prev = std::move(f);
    prev_plan = plan;
  }
  return sum / double(n);
}

TEST(SsaoStability, line_integrals_change_less_from_frame_to_frame_than_points) {
  const double vo = mean_change(core::SsaoMethod::kVolumetric);
  const double points = mean_change(core::SsaoMethod::kPoints);
  std::printf(
      "30-frame turn, 0.5 deg a frame: mean |ao change| reprojected: vo %.5f, points %.5f (%.2fx; "
      "target <= 0.5x)\n",
      vo, points, vo / points);
  EXPECT_LT(vo, points);
}

}  // namespace
