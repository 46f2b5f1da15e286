// The two backends light builtin:default the same way: docs/consistency.md's figures.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "core/reference/consistency.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

const std::vector<std::string> kAovs = {"ambient", "direct", "normal", "depth"};

// One plan drawn by both backends, compared, the figures printed under `label`.
core::ConsistencyReport compare_plan(const core::FramePlan& plan, const std::string& label,
                                     const std::string& modern_platform = "egl",
                                     const std::string& legacy_platform = "osmesa") {
  core::Frame m, l;
  {
    platform::Session s = open_or_fail("modern", modern_platform, plan.width, plan.height);
    m = render_or_fail(s, plan, kAovs);
  }
  {
    platform::Session s = open_or_fail("legacy", legacy_platform, plan.width, plan.height);
    l = render_or_fail(s, plan, kAovs);
  }
  const core::ConsistencyReport r = core::compare_backends(m, l);
  std::printf("[consistency %dx%d %s, modern/%s vs legacy/%s] %s\n", plan.width, plan.height,
              label.c_str(), modern_platform.c_str(), legacy_platform.c_str(),
              r.summary().c_str());
  return r;
}

core::ConsistencyReport compare_at(int w, int h, const std::string& modern_platform,
                                   const std::string& legacy_platform,
                                   const core::Scene& scene = default_scene()) {
  return compare_plan(plan_for(scene, w, h), scene.source, modern_platform, legacy_platform);
}

// The whole frame, shadows and drop shadow included (the modern path without SSAO, which the
// legacy one has not): the lighting AOVs and the colour. The colour's target in Filament's golden
// terms (<= 0.5 % of pixels over 5/255) is met without shadows (next test) and missed with them:
// every differing pixel lies at a shadow edge, where modern's three cascades, 4x4 PCF and
// screen-space bilateral filter and legacy's one map with four taps draw different penumbrae
// (docs/known-defects.md). The figure measured is held here so that it cannot grow unnoticed.
TEST(Consistency, default_scene_agrees_at_640x480_in_aovs_and_colour) {
  const core::ConsistencyReport r = compare_at(640, 480, "egl", "osmesa");
  EXPECT_GT(r.ambient_front.pixels, 40000u);  // a real share of the picture, not a corner
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  // The stereographic table keeps the steep band (the floor at a grazing angle) near the front
  // band's figure; the orthographic sphere map measured 35.4 dB there.
  EXPECT_GE(r.ambient_steep.psnr_db, 48.0);
  EXPECT_GE(r.direct_front.psnr_db, 45.0);
  EXPECT_GE(r.direct_all.psnr_db, 45.0);
  EXPECT_GE(r.color.psnr_db, 35.0);           // measured 36.0 dB
  EXPECT_LE(r.color_over_5_share, 0.019);     // measured 1.78 %; 2.27 % with the per-vertex sun
  EXPECT_LT(r.coverage_mismatch, r.covered / 200);  // silhouettes only: under 0.5%
}

// Shadows planned off: the lighting alone, per pixel on both, the colour in 16 bits on legacy.
TEST(Consistency, default_scene_colour_meets_the_golden_bar_without_shadows) {
  core::PlanSettings ps;
  ps.width = 640;
  ps.height = 480;
  ps.shadows.enabled = false;
  ps.legacy_shadow.enabled = false;
  ps.drop_shadow = false;
  const core::ConsistencyReport r = compare_plan(
      core::plan_frame(default_scene(), default_scene().camera, ps), "builtin:default, no shadows");
  EXPECT_GE(r.color.psnr_db, 42.0);
  EXPECT_LE(r.color_over_5_share, 0.005);
}

// The held-out case of the per-pixel sun: a 10-sided ball (10 segments, 6 rings) under a sun
// 8 degrees above its horizon, where the per-vertex sun read 29 dB. Shadows off: the sun term.
TEST(Consistency, a_coarse_ball_under_a_grazing_sun_agrees_per_pixel) {
  core::Scene s = default_scene();
  s.meshes = {core::make_uv_sphere(1.0f, 10, 6)};
  s.objects = {{"ball", 0, 0, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -4.0f})}};
  s.materials = {{"grey", glm::vec3(0.6f)}};
  s.volumes.clear();
  s.drop_shadow.reset();
  s.camera.position = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.camera.up = {0, 1, 0};
  s.sun.from = glm::normalize(glm::vec3(1.0f, std::tan(glm::radians(8.0f)), 0.0f));
  ++s.geometry_revision;
  core::PlanSettings ps;
  ps.width = 320;
  ps.height = 240;
  ps.shadows.enabled = false;
  ps.legacy_shadow.enabled = false;
  const core::ConsistencyReport r =
      compare_plan(core::plan_frame(s, s.camera, ps), "10-sided ball, sun 8 deg up");
  EXPECT_GT(r.covered, 5000u);
  EXPECT_GE(r.direct_front.psnr_db, 45.0);
  EXPECT_GE(r.direct_all.psnr_db, 45.0);
  EXPECT_GE(r.color.psnr_db, 42.0);
}

TEST(Consistency, agreement_holds_with_the_platforms_swapped_at_320x240) {
  const core::ConsistencyReport r = compare_at(320, 240, "osmesa", "egl");
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  EXPECT_GE(r.direct_front.psnr_db, 45.0);
}

TEST(Consistency, a_real_gltf_model_agrees_too) {
  auto duck = core::load_scene(std::string(TWINLIGHT_ASSETS) + "/models/Duck/Duck.gltf");
  ASSERT_TRUE(duck.ok()) << duck.error().message;
  const core::ConsistencyReport r = compare_at(320, 240, "egl", "osmesa", *duck);
  EXPECT_GT(r.covered, 10000u);
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  EXPECT_GE(r.direct_front.psnr_db, 45.0);
}

}  // namespace
