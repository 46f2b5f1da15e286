// Rigs over time: blending the light rig toward another lerps the ambient exactly, on both
// backends, through the same programs and textures (no extra shader cost), and switching to a
// preset is a blend at t = 1.
#include <cstdio>

#include "core/sh/rig.hpp"
#include "core/sh/rig_presets.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 192, kH = 144;

class RigBlend : public ::testing::TestWithParam<const char*> {};

TEST_P(RigBlend, ambient_at_t_is_the_lerp_of_the_two_rigs) {
  ASSERT_EQ(core::rig_presets().size(), 4u);
  const core::RigDesc* night = core::find_rig_preset("night");
  ASSERT_TRUE(night);
  core::Scene s = default_scene();
  s.volumes.clear();
  platform::Session session = open_or_fail(GetParam(), "auto", kW, kH);
  auto frame_at = [&](float t) {
    core::PlanSettings ps;
    ps.width = kW;
    ps.height = kH;
    ps.light_blend = {night, t};
    return render_or_fail(session, core::plan_frame(s, s.camera, ps), {"ambient", "depth"});
  };
  const core::Frame a = frame_at(0.0f), b = frame_at(1.0f);
  const bool legacy = std::string(GetParam()) == "legacy";
  for (float t : {0.25f, 0.5f, 0.75f}) {
    const core::Frame m = frame_at(t);
    double worst = 0;
    for (size_t i = 0; i < m.aovs.at(core::AovId::kAmbient).data.size(); ++i) {
      const float lerp = (1 - t) * a.aovs.at(core::AovId::kAmbient).data[i] + t * b.aovs.at(core::AovId::kAmbient).data[i];
      worst = std::max(worst, double(std::abs(m.aovs.at(core::AovId::kAmbient).data[i] - lerp)));
    }
    std::printf("%s: blend day -> night at t = %.2f: max |ambient - lerp| %.5f\n", GetParam(), t,
                worst);
    // Legacy: each frame re-encodes its table over its own range, so three 8-bit roundings apart.
    EXPECT_LT(worst, legacy ? 0.012 : 1e-5);
  }
  // A switch is t = 1: the plan's SH is the preset's.
  core::PlanSettings ps;
  ps.light_blend = {night, 1.0f};
  const core::FramePlan p = core::plan_frame(s, s.camera, ps);
  const core::Sh9 expect = core::rig_to_sh(*night, glm::mat3(p.view));
  for (int i = 0; i < 9; ++i) EXPECT_LT(glm::length(p.light_sh_view[i] - expect[i]), 1e-5f);
}

INSTANTIATE_TEST_SUITE_P(Backends, RigBlend, ::testing::Values("modern", "legacy"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
