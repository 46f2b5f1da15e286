// Both backends' pictures have the structure the lighting says, not merely "not black": faces
// turned to the sun are brighter than faces turned from it, and the rig's negative -y light
// darkens downward faces (and only them, but for its lobe's small tail).
#include <cstdio>

#include "core/scene_io/builtin_scene.hpp"
#include "core/sh/rig.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

float luminance(const core::Frame& f, size_t p) {
  return 0.2126f * f.color[4 * p] + 0.7152f * f.color[4 * p + 1] + 0.0722f * f.color[4 * p + 2];
}

class Structure : public ::testing::TestWithParam<const char*> {};

TEST_P(Structure, faces_toward_the_sun_are_brighter_than_faces_away) {
  const core::FramePlan plan = plan_for(default_scene(), kW, kH);
  platform::Session s = open_or_fail(GetParam(), "auto", kW, kH);
  const core::Frame f = render_or_fail(s, plan, {"normal", "depth"});
  const glm::mat3 to_world = glm::transpose(glm::mat3(plan.view));
  double lit = 0, unlit = 0;
  int n_lit = 0, n_unlit = 0;
  for (size_t p = 0; p < size_t(kW) * kH; ++p) {
    if (f.aovs.at(core::AovId::kDepth).data[p] <= 0.0f) continue;
    const glm::vec3 n = to_world * rgb_at(f.aovs.at(core::AovId::kNormal), kW, int(p % kW), int(p / kW));
    if (n.y > 0.95f) lit += luminance(f, p), ++n_lit;       // the floor and tops: n.l = 0.81
    if (n.x < -0.95f) unlit += luminance(f, p), ++n_unlit;  // -x faces: n.l = -0.46, no sun
  }
  std::printf("%s: mean sRGB luminance, up faces %.1f (%d px), -x faces %.1f (%d px)\n", GetParam(),
              lit / n_lit, n_lit, unlit / n_unlit, n_unlit);
  ASSERT_GT(n_lit, 1000);
  ASSERT_GT(n_unlit, 200);
  EXPECT_GT(lit / n_lit, unlit / n_unlit + 40.0);
}

TEST_P(Structure, negative_down_light_darkens_downward_faces_only) {
  core::Scene without = default_scene();
  without.light_rig.axes[core::RigDesc::kNegY] = glm::vec3(0.0f);
  const core::FramePlan with_plan = plan_for(default_scene(), kW, kH);
  const core::FramePlan without_plan = plan_for(without, kW, kH);
  platform::Session s = open_or_fail(GetParam(), "auto", kW, kH);
  const core::Frame a = render_or_fail(s, with_plan, {"ambient", "normal", "depth"});
  const core::Frame b = render_or_fail(s, without_plan, {"ambient", "normal", "depth"});
  const glm::mat3 to_world = glm::transpose(glm::mat3(with_plan.view));
  const float neg = default_scene().light_rig.axes[core::RigDesc::kNegY].r;
  double down = 0, up = 0;
  int n_down = 0, n_up = 0;
  for (size_t p = 0; p < size_t(kW) * kH; ++p) {
    if (a.aovs.at(core::AovId::kDepth).data[p] <= 0.0f) continue;
    const glm::vec3 n = to_world * rgb_at(a.aovs.at(core::AovId::kNormal), kW, int(p % kW), int(p / kW));
    const float d = a.aovs.at(core::AovId::kAmbient).data[3 * p] - b.aovs.at(core::AovId::kAmbient).data[3 * p];
    if (n.y < -0.3f) down += d, ++n_down;
    if (n.y > 0.95f) up += d, ++n_up;
  }
  std::printf(
      "%s: -y light %.2f changes ambient.r by %.4f on downward faces (%d px), %.4f on up faces\n",
      GetParam(), neg, down / n_down, n_down, up / n_up);
  ASSERT_GT(n_down, 50);
  EXPECT_LT(down / n_down, 0.3 * neg);  // clearly darker below: at least 30% of the light's value
  EXPECT_NEAR(up / n_up, neg * 0.0625, 0.004);  // above: only the SH lobe's tail, 1/16 of it
}

INSTANTIATE_TEST_SUITE_P(Backends, Structure, ::testing::Values("modern", "legacy"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
