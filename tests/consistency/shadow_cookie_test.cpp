// The shadow cookie on tests/scenes/sliver.scene.json, the scene built to show the
// talk's sliver: a 50 m wall running toward a low sun, so each cascade's pulled-in near plane
// cuts through it. Pancaked per vertex (settings.shadows.pancake "vertex", the talk's console
// line), the wall's far vertices bend its depth back and light leaks onto the floor along its
// foot; the cookie (shadow_cookie: ["Wall_North"]) bakes the wall onto the near plane and the leak
// is gone. Measured on floor pixels against the ray-cast shadow_reference, > 3 px from an edge;
// and the legacy backend, which bakes the cookie with glDepthRange(0, 0), against modern.
#include <cmath>
#include <cstdio>

#include "core/scene_io/scene_loader.hpp"
#include "core/reference/shadow_truth.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

core::Scene load(const char* name) {
  auto s = core::load_scene(std::string(TWINLIGHT_TEST_SCENES) + "/" + name);
  if (!s) ADD_FAILURE() << s.error().message;
  return s ? std::move(*s) : core::Scene{};
}

core::FramePlan plan(const core::Scene& s, core::Pancake pancake = core::Pancake::kUnset) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.drop_shadow = false;
  ps.shadows.pancake = pancake;
  return core::plan_frame(s, s.camera, ps);
}

// Depth 0 (left out) everywhere but the floor (world y within 2 cm of 0).
core::Aov floor_only(const core::FramePlan& p, const core::Aov& depth) {
  core::Aov out = depth;
  const glm::mat4 inv_view = glm::inverse(p.view);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      float& z = out.data[size_t(y) * kW + x];
      if (z <= 0.0f) continue;
      const glm::vec4 v =
          p.inverse_projection * glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
      const glm::vec3 dir = glm::vec3(v) / v.w;
      const glm::vec3 world = glm::vec3(inv_view * glm::vec4(dir * (z / -dir.z), 1.0f));
      if (std::abs(world.y) > 0.02f) z = 0.0f;
    }
  }
  return out;
}

struct Measured {
  core::ShadowAgreement vs_truth;
  core::Frame frame;
};

Measured measure(const core::Scene& s, const core::FramePlan& p, const char* what) {
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  Measured m;
  m.frame = render_or_fail(session, p, {"shadow", "depth"});
  const core::ShadowReference ref = core::shadow_reference(s, p);
  m.vs_truth =
      core::shadow_agreement(m.frame.aovs.at(core::AovId::kShadow), floor_only(p, m.frame.aovs.at(core::AovId::kDepth)),
                             ref.visibility, floor_only(p, ref.depth), kW, kH, 3);
  std::printf("  %-36s floor px wrong %6zu of %6zu = %6.2f %% (%zu in shadow)\n", what,
              m.vs_truth.pixels - m.vs_truth.agree, m.vs_truth.pixels,
              100.0 * (1.0 - m.vs_truth.share()), m.vs_truth.shadowed_b);
  return m;
}

TEST(ShadowCookie, the_cookie_removes_the_sliver_that_vertex_pancaking_shows) {
  const core::Scene with = load("sliver.scene.json");
  const core::Scene without = load("sliver_no_cookie.scene.json");
  ASSERT_GE(with.find_object("Wall_North"), 0);
  EXPECT_TRUE(with.objects[with.find_object("Wall_North")].shadow_cookie);
  EXPECT_FALSE(without.objects[without.find_object("Wall_North")].shadow_cookie);
  std::printf("sliver.scene.json %dx%d, modern shadow vs shadow_reference:\n", kW, kH);
  const Measured sliver = measure(without, plan(without), "vertex pancaking, no cookie:");
  const Measured cookie = measure(with, plan(with), "vertex pancaking, cookie:");
  const Measured clamp =
      measure(without, plan(without, core::Pancake::kDepthClamp), "depth clamp, no cookie:");
  ASSERT_GT(cookie.vs_truth.pixels, 20000u);
  ASSERT_GT(cookie.vs_truth.shadowed_b, 5000u);
  // The scene shows the sliver (so the cookie has something to remove): a band a few pixels wide
  // along the wall's foot, lit where the truth is shadowed; 1.8 % of the floor at 320x240 (most
  // of its width lies within the 3 px of an edge that the figure leaves out) ...
  EXPECT_GE(1.0 - sliver.vs_truth.share(), 0.01);
  // ... and with the cookie the floor is as right as the box test asks (<= 2 % wrong).
  EXPECT_LE(1.0 - cookie.vs_truth.share(), 0.02);
  // Depth clamp pancakes per fragment: no sliver without a cookie.
  EXPECT_LE(1.0 - clamp.vs_truth.share(), 0.02);

  // The legacy backend bakes the cookie too: its shadow agrees with modern's.
  platform::Session legacy = open_or_fail("legacy", "osmesa", kW, kH);
  const core::Frame l = render_or_fail(legacy, plan(with), {"shadow", "depth"});
  const core::ShadowAgreement a =
      core::shadow_agreement(cookie.frame.aovs.at(core::AovId::kShadow), cookie.frame.aovs.at(core::AovId::kDepth),
                             l.aovs.at(core::AovId::kShadow), l.aovs.at(core::AovId::kDepth), kW, kH, 3);
  std::printf("  legacy vs modern, cookie: %.3f %% of %zu px agree\n", 100.0 * a.share(), a.pixels);
  EXPECT_GE(a.share(), 0.95);
}

}  // namespace
