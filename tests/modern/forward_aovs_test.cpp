// The modern forward pass against closed forms: its AOVs are the plan's numbers, evaluated per
// pixel, and the floor's normal and depth are what the camera's geometry says.
#include <cmath>
#include <cstdio>

#include "core/sh/sh.hpp"
#include "core/base/view.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

class ModernAovs : public ::testing::Test {
 protected:
  void SetUp() override {
    core::PlanSettings ps;  // the SH and sun path alone: no volume
    ps.width = kW;
    ps.height = kH;
    ps.volumes = false;
    plan_ = core::plan_frame(default_scene(), default_scene().camera, ps);
    platform::Session s = open_or_fail("modern", "egl", kW, kH);
    frame_ = render_or_fail(s, plan_, {"ambient", "direct", "normal", "depth"});
  }
  core::FramePlan plan_;
  core::Frame frame_;
};

TEST_F(ModernAovs, ambient_is_the_view_space_sh_at_the_pixel_normal) {
  float worst = 0.0f;
  size_t n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (frame_.aovs[core::AovId::kDepth].data[y * kW + x] <= 0.0f) continue;
      const glm::vec3 nrm = rgb_at(frame_.aovs[core::AovId::kNormal], kW, x, y);
      const glm::vec3 expect = core::sh_eval(plan_.light_sh_view, nrm);
      worst = std::max(worst, glm::length(rgb_at(frame_.aovs[core::AovId::kAmbient], kW, x, y) - expect));
      ++n;
    }
  }
  std::printf("ambient vs SH at the normal: max error %.2e over %zu pixels\n", worst, n);
  EXPECT_GT(n, size_t(kW * kH / 2));
  EXPECT_LT(worst, 1e-4f);
}

TEST_F(ModernAovs, direct_is_lambert_of_the_sun_at_the_pixel_normal) {
  float worst = 0.0f;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (frame_.aovs[core::AovId::kDepth].data[y * kW + x] <= 0.0f) continue;
      const glm::vec3 nrm = rgb_at(frame_.aovs[core::AovId::kNormal], kW, x, y);
      const glm::vec3 expect =
          plan_.sun_radiance * std::max(0.0f, glm::dot(nrm, plan_.sun_dir_view));
      worst = std::max(worst, glm::length(rgb_at(frame_.aovs[core::AovId::kDirect], kW, x, y) - expect));
    }
  }
  std::printf("direct vs I c max(0, n.l): max error %.2e\n", worst);
  EXPECT_LT(worst, 1e-4f);
}

TEST_F(ModernAovs, floor_pixel_has_the_analytic_normal_and_linear_depth) {
  const int x = kW / 2, y = kH - 8;  // bottom centre of the frame: the floor
  const glm::vec3 up_view = glm::mat3(plan_.view) * glm::vec3(0, 1, 0);
  const glm::vec3 nrm = rgb_at(frame_.aovs[core::AovId::kNormal], kW, x, y);
  EXPECT_LT(glm::length(nrm - up_view), 1e-4f);
  // The pixel centre's ray in view space, intersected with the floor plane y = 0.
  const float ndc_x = (x + 0.5f) / kW * 2 - 1, ndc_y = 1 - (y + 0.5f) / kH * 2;
  const glm::vec4 v = glm::inverse(plan_.projection) * glm::vec4(ndc_x, ndc_y, 1, 1);
  const glm::vec3 dir = glm::normalize(glm::vec3(v) / v.w);
  const glm::vec3 origin_view = glm::vec3(plan_.view * glm::vec4(0, 0, 0, 1));  // world origin
  const float t = glm::dot(origin_view, up_view) / glm::dot(dir, up_view);  // plane through origin
  const float expect = -(t * dir).z;
  const float got = frame_.aovs[core::AovId::kDepth].data[y * kW + x];
  std::printf("floor depth: rendered %.5f m, analytic %.5f m\n", got, expect);
  EXPECT_NEAR(got, expect, 1e-3f * expect);
}

}  // namespace
