// The legacy main pass lit in one pass (backend_legacy/lit_pass.hpp: the ambient table blended to
// the lit cube by the sun's visibility) against the colour pass and the sun's additive pass, on
// scenes the plan lights in one pass: the town, and builtin:default planned without its volume.
// The two differ by the 8-bit tables alone: the lit cube holds the ambient and the sun in one
// texel (at exposure / scale), where the two passes read the ambient from the sphere table and
// the sun from the sun cube, and the one pass applies the shadow in the combiner rather than the
// blender. Measured (sRGB levels of the colour image, the largest channel): town 16 mean 0.144,
// 0.026 % of the pixels beyond 2 levels, 1 pixel beyond 8 (a coplanar edge); default without its
// volume mean 0.258, 0.029 % beyond 2, none beyond 8; default with it mean 0.212, the same shares. The bounds hold them with room, and a wrong
// term (the sun without its shadow, the ambient doubled) is off by tens of levels over whole
// surfaces.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

namespace {

using namespace testing_gl;
constexpr int kW = 640, kH = 480;

core::FramePlan plan(const core::Scene& scene, bool one_pass, bool volumes = true) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.target = core::PlanTarget::kLegacy;
  ps.volumes = volumes;
  ps.legacy_one_pass = one_pass;
  return core::plan_frame(scene, scene.camera, ps);
}

struct Levels {
  double mean = 0.0;
  double beyond_2 = 0.0;  // share of the pixels more than 2 levels apart
  double beyond_8 = 0.0;
  int max = 0;
};

Levels compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  Levels l;
  const size_t pixels = a.size() / 4;
  for (size_t p = 0; p < pixels; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[4 * p + c]) - int(b[4 * p + c])));
    l.mean += d;
    l.beyond_2 += d > 2;
    l.beyond_8 += d > 8;
    l.max = std::max(l.max, d);
  }
  l.mean /= double(pixels);
  l.beyond_2 /= double(pixels);
  l.beyond_8 /= double(pixels);
  return l;
}

void expect_one_pass_equals_two(const core::Scene& scene, bool volumes, const char* name) {
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  const core::FramePlan one = plan(scene, true, volumes), two = plan(scene, false, volumes);
  ASSERT_TRUE(one.legacy_one_pass()) << name;
  EXPECT_EQ(one.vertex_blend.filled() > 0, volumes && !scene.volumes.empty()) << name;
  ASSERT_FALSE(two.legacy_one_pass()) << name;
  ASSERT_TRUE(one.legacy_shadow.enabled) << name << ": no sun map to blend by";
  const core::Frame a = render_or_fail(s, one, {}), b = render_or_fail(s, two, {});
  const Levels l = compare(a.color, b.color);
  std::printf("%s: lit cube scale %d\n", name, one.lit_cube.scale);
  std::printf("%s: mean %.3f levels, %.4f %% beyond 2, %.5f %% beyond 8, max %d\n", name, l.mean,
              100.0 * l.beyond_2, 100.0 * l.beyond_8, l.max);
  EXPECT_LT(l.mean, 0.4) << name;
  EXPECT_LT(l.beyond_2, 0.002) << name;
  EXPECT_LT(l.beyond_8, 0.0001) << name;
}

TEST(LegacyOnePass, town_frame_equals_the_two_pass_frame) {
  const core::Scene town = core::load_scene("builtin:town?blocks=16&seed=1").value();
  expect_one_pass_equals_two(town, true, "town 16");
}

TEST(LegacyOnePass, default_scene_without_its_volume_equals_the_two_pass_frame) {
  expect_one_pass_equals_two(default_scene(), false, "default, no volume");
}

TEST(LegacyOnePass, default_scene_with_its_volume_equals_the_two_pass_frame) {
  expect_one_pass_equals_two(default_scene(), true, "default");
}

}  // namespace
