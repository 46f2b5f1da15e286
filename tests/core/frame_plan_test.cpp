// FramePlan and the legacy sphere table: view-space numbers equal the world-space ones moved.
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/sh/rig.hpp"
#include "core/sh/sphere_lut.hpp"
#include "core/base/view.hpp"

namespace twinlight::core {
namespace {

Scene default_scene() {
  return make_builtin_scene("default").value();
}

TEST(FramePlan, view_space_ambient_at_view_normal_equals_world_ambient_at_world_normal) {
  const Scene s = default_scene();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  const Sh9 world = rig_to_sh(s.light_rig);
  const glm::mat3 r(p.view);
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  float worst = 0.0f;
  for (int i = 0; i < 500; ++i) {
    const glm::vec3 n = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    worst = std::max(worst, glm::length(sh_eval(p.light_sh_view, r * n) - sh_eval(world, n)));
  }
  std::printf("max |view - world| ambient: %.2e\n", worst);
  EXPECT_LT(worst, 1e-5f);
}

TEST(FramePlan, sun_is_moved_into_view_space_and_dark_rig_has_four_coefficients) {
  const Scene s = default_scene();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  const glm::vec3 expect = glm::normalize(glm::mat3(p.view) * s.sun.from);
  EXPECT_NEAR(glm::length(p.sun_dir_view - expect), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(p.sun_radiance - s.sun.color * s.sun.intensity), 0.0f, 1e-6f);
  const Sh4 dark = sh_truncate4(rig_to_sh(s.dark_rig, glm::mat3(p.view)));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(glm::length(p.dark_sh_view[i] - dark[i]), 0.0f, 1e-6f);
  EXPECT_EQ(p.draws.size(), s.objects.size());
}

TEST(FramePlan, linear_depth_inverts_the_projection) {
  const Scene s = default_scene();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  for (float z : {0.2f, 1.0f, 7.5f, 60.0f}) {
    const glm::vec4 clip = p.projection * glm::vec4(0.0f, 0.0f, -z, 1.0f);
    const float window = 0.5f * clip.z / clip.w + 0.5f;
    EXPECT_NEAR(linear_depth_from_window(window, p.near, p.far), z, 1e-3f * z);
  }
}

TEST(SphereLut, texel_decodes_to_the_sh_at_its_normal_within_half_a_step) {
  const Scene s = default_scene();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  const SphereLut& lut = p.ambient_lut_aov;
  ASSERT_EQ(lut.size, 64);
  float worst = 0.0f;
  for (int j = 0; j < lut.size; ++j) {
    for (int i = 0; i < lut.size; ++i) {
      const glm::vec3 n = sphere_lut_normal((i + 0.5f) / lut.size, (j + 0.5f) / lut.size);
      const glm::vec3 err =
          glm::abs(lut.decode(&lut.rgba[4 * (j * lut.size + i)]) - sh_eval(p.light_sh_view, n));
      worst = std::max(worst, std::max({err.r, err.g, err.b}));
    }
  }
  const float half_step = 0.5f / 255.0f * std::max({lut.scale.r, lut.scale.g, lut.scale.b});
  std::printf(
      "table range lo (%.3f %.3f %.3f) scale (%.3f %.3f %.3f); worst %.5f, half step %.5f\n",
      lut.lo.r, lut.lo.g, lut.lo.b, lut.scale.r, lut.scale.g, lut.scale.b, worst, half_step);
  EXPECT_LE(worst, half_step + 1e-6f);
}

TEST(SphereLut, texel_normals_are_unit_and_the_coordinate_map_inverts_them) {
  EXPECT_NEAR(glm::length(sphere_lut_normal(0.5f, 0.5f) - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  for (float s : {0.1f, 0.3f, 0.5f, 0.77f, 0.9f}) {
    for (float t : {0.2f, 0.5f, 0.64f}) {
      const glm::vec3 n = sphere_lut_normal(s, t);
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
      if (glm::length(glm::vec2(s, t) - 0.5f) < 0.5f) {
        const glm::vec2 c = sphere_lut_coord(n);
        EXPECT_NEAR(c.x, s, 1e-5f);
        EXPECT_NEAR(c.y, t, 1e-5f);
      }
    }
  }
  // The silhouette (n.z = 0) lands at stereographic radius 1, inside the disk of radius rho.
  const glm::vec2 rim = sphere_lut_coord({1, 0, 0});
  EXPECT_NEAR(rim.x, 0.5f + 0.5f / kSphereLutRho, 1e-6f);
}

TEST(SphereLut, texture_matrix_with_projective_divide_gives_the_coordinate) {
  const auto m = sphere_lut_texture_matrix();
  const glm::mat4 tm = glm::make_mat4(m.data());
  for (const glm::vec3 n : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.3f, 0.9f, 0.2f)),
                            glm::normalize(glm::vec3(-0.7f, 0.2f, -0.3f))}) {
    const glm::vec4 g = tm * glm::vec4(n, 1.0f);
    const glm::vec2 c = sphere_lut_coord(n);
    EXPECT_NEAR(g.x / g.w, c.x, 1e-6f);
    EXPECT_NEAR(g.y / g.w, c.y, 1e-6f);
  }
}

}  // namespace
}  // namespace twinlight::core
