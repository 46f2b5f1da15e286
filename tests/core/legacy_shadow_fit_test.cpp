// The legacy path's one sun map (core/shadows/legacy_shadow_fit.hpp): it covers what the camera sees,
// and a small camera move shifts it by whole texels only (shadows do not swim).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/shadows/legacy_shadow_fit.hpp"
#include "core/base/view.hpp"

namespace twinlight::core {
namespace {

TEST(LegacyShadowFit, covers_the_view_and_moves_by_whole_texels) {
  const Scene s = make_builtin_scene("default").value();
  const float aspect = 4.0f / 3.0f;
  Camera cam = s.camera;
  const LegacyShadowSettings settings;
  const LegacyShadowPlan a = fit_legacy_shadow(s, cam, aspect, view_matrix(cam), settings);
  ASSERT_TRUE(a.enabled);
  // Every object's origin the camera looks at lies inside the map, depth included.
  int inside = 0, seen = 0;
  const glm::mat4 vp = projection_matrix(cam, aspect) * view_matrix(cam);
  for (const Object& o : s.objects) {
    const glm::vec4 p = o.world[3];
    const glm::vec4 c = vp * p;
    if (c.w <= 0 || std::abs(c.x) > c.w || std::abs(c.y) > c.w) continue;
    ++seen;
    const glm::vec4 t = a.view_to_texture * (view_matrix(cam) * p);
    inside += t.x >= 0 && t.x <= 1 && t.y >= 0 && t.y <= 1 && t.z >= 0 && t.z <= 1;
  }
  // A small move: the same point lands on the map shifted by whole texels.
  cam.position += glm::vec3(0.013f, 0.0f, -0.021f);
  cam.target += glm::vec3(0.013f, 0.0f, -0.021f);
  const LegacyShadowPlan b = fit_legacy_shadow(s, cam, aspect, view_matrix(cam), settings);
  const glm::vec4 p(0.3f, 0.0f, 0.7f, 1.0f);
  const glm::vec2 ta = glm::vec2(a.world_to_light * p) * 0.5f * float(a.resolution);
  const glm::vec2 tb = glm::vec2(b.world_to_light * p) * 0.5f * float(b.resolution);
  const glm::vec2 shift = tb - ta;
  std::printf(
      "map texel %.4f m, depth %.2f m; %d of %d objects in view inside the map; a 2.5 cm "
      "move shifts it by (%.4f, %.4f) texels\n",
      a.texel_world, a.depth_range, inside, seen, shift.x, shift.y);
  EXPECT_EQ(inside, seen);
  EXPECT_GT(seen, 4);
  EXPECT_FLOAT_EQ(a.texel_world, b.texel_world);
  EXPECT_NEAR(shift.x, std::round(shift.x), 1e-2f);
  EXPECT_NEAR(shift.y, std::round(shift.y), 1e-2f);
  // The texgen planes are the rows of view_to_texture.
  const glm::vec4 e = view_matrix(cam) * p;
  EXPECT_NEAR(glm::dot(b.texgen_planes[0], e), (b.view_to_texture * e).x, 1e-5f);
  EXPECT_NEAR(glm::dot(b.texgen_planes[2], e), (b.view_to_texture * e).z, 1e-5f);
}

}  // namespace
}  // namespace twinlight::core
