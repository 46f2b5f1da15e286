// The two backends light builtin:default the same way: docs/consistency.md's figures.
#include <cstdio>

#include "core/reference/consistency.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

const std::vector<std::string> kAovs = {"ambient", "direct", "normal", "depth"};

core::ConsistencyReport compare_at(int w, int h, const std::string& modern_platform,
                                   const std::string& legacy_platform,
                                   const core::Scene& scene = default_scene()) {
  const core::FramePlan plan = plan_for(scene, w, h);
  core::Frame m, l;
  {
    platform::Session s = open_or_fail("modern", modern_platform, w, h);
    m = render_or_fail(s, plan, kAovs);
  }
  {
    platform::Session s = open_or_fail("legacy", legacy_platform, w, h);
    l = render_or_fail(s, plan, kAovs);
  }
  const core::ConsistencyReport r = core::compare_backends(m, l);
  std::printf("[consistency %dx%d modern/%s vs legacy/%s] %s\n", w, h, modern_platform.c_str(),
              legacy_platform.c_str(), r.summary().c_str());
  return r;
}

TEST(Consistency, default_scene_ambient_and_direct_agree_to_40_db_at_640x480) {
  const core::ConsistencyReport r = compare_at(640, 480, "egl", "osmesa");
  EXPECT_GT(r.ambient_front.pixels, 40000u);  // a real share of the picture, not a corner
  EXPECT_GE(r.ambient_front.psnr_db, 40.0);
  // Not required by docs/consistency.md, but held: the stereographic table keeps the steep band (the floor
  // at a grazing angle) above 40 dB too; the orthographic sphere map measured 35.4 dB there.
  EXPECT_GE(r.ambient_steep.psnr_db, 40.0);
  EXPECT_GE(r.direct_front.psnr_db, 40.0);
  EXPECT_GE(r.direct_all.psnr_db, 40.0);
  EXPECT_LT(r.coverage_mismatch, r.covered / 200);  // silhouettes only: under 0.5%
}

TEST(Consistency, agreement_holds_with_the_platforms_swapped_at_320x240) {
  const core::ConsistencyReport r = compare_at(320, 240, "osmesa", "egl");
  EXPECT_GE(r.ambient_front.psnr_db, 40.0);
  EXPECT_GE(r.direct_front.psnr_db, 40.0);
}

TEST(Consistency, a_real_gltf_model_agrees_too) {
  auto duck = core::load_scene(std::string(TWINLIGHT_ASSETS) + "/models/Duck/Duck.gltf");
  ASSERT_TRUE(duck.ok()) << duck.error().message;
  const core::ConsistencyReport r = compare_at(320, 240, "egl", "osmesa", *duck);
  EXPECT_GT(r.covered, 10000u);
  EXPECT_GE(r.ambient_front.psnr_db, 40.0);
  EXPECT_GE(r.direct_front.psnr_db, 40.0);
}

}  // namespace
