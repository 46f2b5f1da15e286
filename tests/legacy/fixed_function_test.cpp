// The fixed-function path against closed forms: the floor's ambient through the stereographic
// table and its per-vertex sun, within the 8-bit steps that the encoding states.
#include <cmath>
#include <cstdio>

#include "backend_legacy/legacy_backend.hpp"
#include "core/sh/sh.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

TEST(Legacy, floor_ambient_and_direct_match_the_closed_form_within_their_8_bit_steps) {
  core::PlanSettings ps;  // the SH and sun path alone: no volume
  ps.width = kW;
  ps.height = kH;
  ps.volumes = false;
  const core::FramePlan plan = core::plan_frame(default_scene(), default_scene().camera, ps);
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  const core::Frame f = render_or_fail(s, plan, {"ambient", "direct", "normal", "depth"});
  const glm::vec3 up_view = glm::mat3(plan.view) * glm::vec3(0, 1, 0);
  const glm::vec3 ambient = core::sh_eval(plan.light_sh_view, up_view);
  const glm::vec3 direct = plan.sun_radiance * std::max(0.0f, glm::dot(up_view, plan.sun_dir_view));
  const float amb_step = std::max({plan.ambient_lut_aov.scale.r, plan.ambient_lut_aov.scale.g,
                                   plan.ambient_lut_aov.scale.b}) /
                         255.0f;
  const float dir_step = 1.0f / (255.0f * plan.direct_aov_gain);
  float amb_worst = 0, dir_worst = 0, nrm_worst = 0;
  int n = 0;
  for (int y = kH - 40; y < kH; ++y) {  // the bottom rows are floor only
    for (int x = 0; x < kW; ++x) {
      const glm::vec3 a = rgb_at(f.aovs.at(core::AovId::kAmbient), kW, x, y),
                      d = rgb_at(f.aovs.at(core::AovId::kDirect), kW, x, y);
      amb_worst =
          std::max(amb_worst, std::max({std::abs(a.r - ambient.r), std::abs(a.g - ambient.g),
                                        std::abs(a.b - ambient.b)}));
      dir_worst = std::max(dir_worst, std::max({std::abs(d.r - direct.r), std::abs(d.g - direct.g),
                                                std::abs(d.b - direct.b)}));
      nrm_worst = std::max(nrm_worst, glm::length(rgb_at(f.aovs.at(core::AovId::kNormal), kW, x, y) - up_view));
      ++n;
    }
  }
  std::printf(
      "floor (%d px): ambient max err %.5f (step %.5f), direct max err %.5f (step %.5f), normal "
      "%.4f\n",
      n, amb_worst, amb_step, dir_worst, dir_step, nrm_worst);
  EXPECT_LE(amb_worst, 2.0f * amb_step);  // table quantisation + framebuffer quantisation
  EXPECT_LE(dir_worst, 1.0f * dir_step);  // one rounding in the framebuffer
  EXPECT_LT(nrm_worst, 0.02f);            // 8-bit cube texels
}

TEST(Legacy, refuses_a_core_profile_context_with_a_clear_error) {
  platform::ContextDesc d;
  d.platform = platform::PlatformKind::kOsmesa;
  d.profile = platform::Profile::kCore45;
  auto ctx = platform::create_context(d);
  ASSERT_TRUE(ctx.ok()) << ctx.error().message;
  auto b = legacy::create_backend((*ctx)->get_proc_address());
  ASSERT_FALSE(b.ok());
  std::printf("%s\n", b.error().message.c_str());
  EXPECT_NE(b.error().message.find("compatibility"), std::string::npos);
}

}  // namespace
