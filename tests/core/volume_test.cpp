// Ambient-volume blend against its definition (docs/ambient-volumes.md).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/sh/volume.hpp"

namespace twinlight::core {
namespace {

Volume sphere(glm::vec3 c, float radius, float falloff = 0.0f) {
  Volume v;
  v.center = c;
  v.size = glm::vec3(2.0f * radius);
  v.falloff_start = falloff;
  return v;
}

TEST(Volume, sphere_blend_is_the_linear_falloff_of_the_distance_in_radii) {
  for (float f : {0.0f, 0.5f, 0.85f}) {
    const Volume v = sphere({1, 2, 3}, 2.0f, f);
    for (float d : {0.0f, 0.4f, 1.0f, 1.7f, 1.9f, 2.0f, 2.5f}) {
      const float x = d / 2.0f;
      const float expect = std::clamp((1 - x) / (1 - f), 0.0f, 1.0f);
      EXPECT_NEAR(volume_blend(v, glm::vec3(1, 2, 3) + glm::vec3(0, 0, d)), expect, 1e-6f)
          << f << " " << d;
    }
  }
}

TEST(Volume, box_is_one_at_its_centre_zero_on_its_faces_and_outside) {
  Volume b;
  b.shape = Volume::Shape::kBox;
  b.center = {0, 1, 0};
  b.size = {4, 2, 6};
  EXPECT_NEAR(volume_blend(b, {0, 1, 0}), 1.0f, 1e-6f);
  for (glm::vec3 face : {glm::vec3(2, 1, 0), glm::vec3(0, 2, 0), glm::vec3(0, 1, -3),
                         glm::vec3(2, 2, 3), glm::vec3(1.3f, 0, 2.1f), glm::vec3(-2, 1.5f, 1)}) {
    EXPECT_NEAR(volume_blend(b, face), 0.0f, 1e-5f) << face.x << " " << face.y << " " << face.z;
  }
  EXPECT_EQ(volume_blend(b, {2.01f, 1, 0}), 0.0f);
  EXPECT_EQ(volume_blend(b, {0, 1, 3.5f}), 0.0f);
  // Along an axis the cube-to-ball map is the identity: the box blends like its inscribed sphere.
  EXPECT_NEAR(volume_blend(b, {1.0f, 1, 0}), 0.5f, 1e-6f);
}

TEST(Volume, cube_to_ball_maps_the_cube_onto_the_ball) {
  float worst_face = 0.0f, worst_inside = -1e9f;
  for (float a = -1.0f; a <= 1.0f; a += 0.125f) {
    for (float b = -1.0f; b <= 1.0f; b += 0.125f) {
      worst_face = std::max(worst_face, std::abs(glm::length(cube_to_ball({1.0f, a, b})) - 1.0f));
      worst_inside =
          std::max(worst_inside, glm::length(cube_to_ball({0.5f * a, 0.5f * b, 0.3f})) - 1.0f);
    }
  }
  std::printf("face points off the unit sphere by at most %.2e\n", worst_face);
  EXPECT_LT(worst_face, 1e-6f);
  EXPECT_LT(worst_inside, 0.0f);
}

TEST(Volume, rotated_non_uniform_box_blends_in_its_own_frame) {
  Volume b;
  b.shape = Volume::Shape::kBox;
  b.center = {3, 0, -1};
  b.size = {6, 2, 1};
  b.rotation_deg = {0, 90, 0};  // the long local X axis now lies along world -Z
  // 2.5 m along local X from the centre is world (3, 0, -1) + 2.5 * (0, 0, -1).
  const float along = volume_blend(b, {3, 0, -3.5f});
  EXPECT_NEAR(along, 1.0f - 2.5f / 3.0f, 1e-5f);
  EXPECT_EQ(volume_blend(b, {5.5f, 0, -1}),
            0.0f);  // 2.5 m along world X is outside (half-depth 0.5)
  b.rotation_deg = {30, 0, 45};
  const glm::mat4 m = volume_to_world(b);
  const glm::vec3 p = glm::vec3(m * glm::vec4(0.4f, 0.0f, 0.0f, 1.0f));  // local (0.4, 0, 0)
  EXPECT_NEAR(volume_blend(b, p), 0.6f, 1e-5f);
}

TEST(Volume, overlapping_volumes_combine_as_one_minus_the_product) {
  const std::vector<Volume> vs = {sphere({0, 0, 0}, 2.0f), sphere({1, 0, 0}, 2.0f)};
  const glm::vec3 p(0.5f, 0, 0);
  const float a = volume_blend(vs[0], p), b = volume_blend(vs[1], p);
  EXPECT_NEAR(volumes_blend(vs, p), 1 - (1 - a) * (1 - b), 1e-6f);
  EXPECT_NEAR(volumes_blend(vs, p), 1 - 0.25f * 0.25f, 1e-6f);  // each 0.75 alone
}

TEST(Volume, plan_gives_per_vertex_blend_only_where_a_proxy_reaches) {
  const Scene s = make_builtin_scene("default").value();
  ASSERT_EQ(s.volumes.size(), 1u);
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  ASSERT_EQ(p.vertex_blend.size(), p.draws.size());
  for (size_t d = 0; d < p.draws.size(); ++d) {
    const std::string& name = s.objects[p.draws[d].object].name;
    const bool expect = name == "Room" || name == "Floor";
    EXPECT_EQ(!p.vertex_blend[d].empty(), expect) << name;
    if (name == "Room") {
      const float mx = *std::max_element(p.vertex_blend[d].begin(), p.vertex_blend[d].end());
      EXPECT_NEAR(mx, 1.0f, 1e-6f);  // the room's inner faces sit inside the delayed falloff
    }
  }
  PlanSettings no_volumes;
  no_volumes.volumes = false;
  const FramePlan off = plan_frame(s, s.camera, no_volumes);
  EXPECT_TRUE(off.volumes.empty());
  ASSERT_EQ(off.vertex_blend.size(), off.draws.size());
  for (size_t d = 0; d < off.draws.size(); ++d) EXPECT_TRUE(off.vertex_blend[d].empty());
}

TEST(Volume, light_and_dark_tables_share_one_encoding) {
  const Scene s = make_builtin_scene("default").value();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  EXPECT_EQ(p.ambient_lut_aov.lo, p.dark_lut_aov.lo);
  EXPECT_EQ(p.ambient_lut_aov.scale, p.dark_lut_aov.scale);
}

}  // namespace
}  // namespace twinlight::core
