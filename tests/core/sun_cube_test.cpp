// The legacy path's per-pixel sun table (core/sh/sun_cube.hpp) against I c max(0, n.l) at every
// texel centre, its combiner scale, and the frame plan's two encodings; the lit cube (ambient plus
// sun) and when the plan bakes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/plan/frame_plan.hpp"
#include "core/scene_io/builtin_scene.hpp"
#include "core/sh/normal_cube.hpp"
#include "core/sh/sun_cube.hpp"

using namespace twinlight::core;

TEST(SunCube, every_texel_holds_the_clamped_lobe_at_its_direction) {
  const glm::vec3 l = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
  const glm::vec3 radiance(1.2f, 1.0f, 0.6f);
  const float gain = 0.7f;
  const SunCube cube = bake_sun_cube(l, radiance, gain, 16);
  ASSERT_EQ(cube.size, 16);
  double worst = 0.0;
  int lit = 0;
  for (int f = 0; f < 6; ++f) {
    ASSERT_EQ(cube.rgba[f].size(), 16u * 16u * 4u);
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        const glm::vec3 n = cube_face_direction(f, (i + 0.5f) / 16, (j + 0.5f) / 16);
        const uint8_t* t = &cube.rgba[f][4 * (j * 16 + i)];
        const glm::vec3 want = radiance * std::max(0.0f, glm::dot(n, l));
        const glm::vec3 got = cube.decode(t);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(got[c] - want[c])));
        EXPECT_EQ(t[3], 255);
        lit += t[0] > 0;
      }
    }
  }
  EXPECT_LE(worst, 0.5 / (255.0 * gain) + 1e-6);  // half an 8-bit step of the encoding
  EXPECT_GT(lit, 6 * 16 * 16 / 3);                 // about half the sphere faces the sun
  EXPECT_LT(lit, 6 * 16 * 16 * 2 / 3);
}

TEST(SunCube, texels_round_as_lround_does) {
  // Every texel is lround(clamp(gain I c max(0, n.l)) * 255), computed here the plain way, over
  // a range of gains that puts many texels near half a step.
  const glm::vec3 l = glm::normalize(glm::vec3(-0.2f, 0.9f, 0.4f));
  const glm::vec3 radiance(1.3f, 0.9f, 0.45f);
  for (float gain = 0.05f; gain < 1.2f; gain += 0.0137f) {
    const SunCube cube = bake_sun_cube(l, radiance, gain, 8);
    for (int f = 0; f < 6; ++f) {
      for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) {
          const glm::vec3 n = cube_face_direction(f, (i + 0.5f) / 8, (j + 0.5f) / 8);
          const float ndl = std::max(0.0f, glm::dot(n, l));
          const glm::vec3 c = radiance * gain;
          for (int k = 0; k < 3; ++k) {
            const long want = std::lround(std::clamp(c[k] * ndl, 0.0f, 1.0f) * 255.0f);
            ASSERT_EQ(cube.rgba[f][4 * (j * 8 + i) + k], want) << gain << " " << f << " " << i;
          }
        }
      }
    }
  }
}

TEST(SunCube, the_encoding_clips_above_one_and_the_combiner_scale_holds_the_peak) {
  const SunCube cube = bake_sun_cube(glm::vec3(0, 0, 1), glm::vec3(3.0f), 1.0f, 8);
  const uint8_t* centre = &cube.rgba[4][4 * (4 * 8 + 4)];  // +Z face, toward the sun
  EXPECT_EQ(centre[0], 255);
  EXPECT_EQ(sun_combiner_scale(glm::vec3(0.9f), 1.0f), 1);
  EXPECT_EQ(sun_combiner_scale(glm::vec3(1.5f, 1.0f, 0.5f), 1.0f), 2);
  EXPECT_EQ(sun_combiner_scale(glm::vec3(2.0f), 0.7f), 2);
  EXPECT_EQ(sun_combiner_scale(glm::vec3(3.0f), 1.0f), 4);
  EXPECT_EQ(sun_combiner_scale(glm::vec3(9.0f), 1.0f), 4);  // beyond GL_RGB_SCALE: clipped
}

TEST(SunCube, the_plan_bakes_both_encodings_for_legacy_only) {
  const Scene scene = make_builtin_scene("default").value();
  PlanSettings ps;
  ps.target = PlanTarget::kLegacy;
  const FramePlan p = plan_frame(scene, scene.camera, ps);
  EXPECT_EQ(p.sun_cube_color.size, ps.sun_cube_size);
  EXPECT_EQ(p.sun_cube_aov.size, ps.sun_cube_size);
  EXPECT_FLOAT_EQ(p.sun_cube_color.gain, p.exposure / float(p.sun_combiner_scale));
  EXPECT_FLOAT_EQ(p.sun_cube_aov.gain, p.direct_aov_gain);
  ps.target = PlanTarget::kModern;
  EXPECT_EQ(plan_frame(scene, scene.camera, ps).sun_cube_color.size, 0);
}

TEST(LitCube, every_texel_holds_the_ambient_plus_the_lobe) {
  const glm::vec3 l = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
  const glm::vec3 radiance(1.2f, 1.0f, 0.6f);
  const float exposure = 1.3f;
  // An ambient that rises toward +Y and reaches past the colour table's clamp (exposure A <= 2).
  Sh9 sh{};
  sh[0] = glm::vec3(6.0f, 4.0f, 1.0f);
  sh[1] = glm::vec3(3.0f, 1.0f, 0.5f);
  const LitCube lit = bake_lit_cube(sh, l, radiance, exposure, 16, sun_cube_directions(16));
  const SunCube& cube = lit.table;
  ASSERT_EQ(cube.size, 16);
  EXPECT_EQ(lit.scale, 4);  // 2 of ambient and 1.56 of sun
  EXPECT_FLOAT_EQ(cube.gain, exposure / 4.0f);
  double worst = 0.0;
  int ambient_clamped = 0;
  for (int f = 0; f < 6; ++f) {
    for (int j = 0; j < 16; ++j) {
      for (int i = 0; i < 16; ++i) {
        const glm::vec3 n = cube_face_direction(f, (i + 0.5f) / 16, (j + 0.5f) / 16);
        const glm::vec3 a = sh_eval(sh, n);
        const glm::vec3 want =
            glm::clamp(a, 0.0f, 2.0f / exposure) + radiance * std::max(0.0f, glm::dot(n, l));
        const glm::vec3 got = cube.decode(&cube.rgba[f][4 * (j * 16 + i)]);
        for (int c = 0; c < 3; ++c) {
          worst = std::max(worst, double(std::abs(got[c] - want[c])));
          ambient_clamped += exposure * a[c] > 2.0f;
        }
      }
    }
  }
  EXPECT_LE(worst, 0.5 / (255.0 * cube.gain) + 1e-5);  // half an 8-bit step of the encoding
  EXPECT_GT(ambient_clamped, 0);
}

TEST(LitCube, the_scale_is_the_smallest_that_holds_the_brightest_texel) {
  const glm::vec3 up(0, 1, 0);
  Sh9 sh{};
  const auto scale_for = [&](float sun, float exposure) {
    return bake_lit_cube(sh, up, glm::vec3(sun), exposure, 8, sun_cube_directions(8)).scale;
  };
  EXPECT_EQ(scale_for(0.9f, 1.0f), 1);  // no ambient: the sun's peak alone (a texel near +Y)
  EXPECT_EQ(scale_for(1.5f, 1.0f), 2);
  EXPECT_EQ(scale_for(1.5f, 2.0f), 4);
  sh[0] = glm::vec3(2.0f);              // 0.56 of ambient everywhere
  EXPECT_EQ(scale_for(0.9f, 1.0f), 2);
  const LitCube c = bake_lit_cube(sh, up, glm::vec3(0.9f), 1.0f, 8, sun_cube_directions(8));
  EXPECT_FLOAT_EQ(c.table.gain, 0.5f);
}

TEST(LitCube, the_plan_bakes_it_for_legacy_with_a_sun_within_twice_the_exposure) {
  const Scene scene = make_builtin_scene("default").value();
  ASSERT_FALSE(scene.volumes.empty());  // its volume's draws keep two passes; the cube is baked
  PlanSettings ps;
  ps.target = PlanTarget::kLegacy;
  const FramePlan p = plan_frame(scene, scene.camera, ps);
  ASSERT_TRUE(p.legacy_one_pass());
  EXPECT_GT(p.vertex_blend.filled(), 0u);
  EXPECT_LE(p.sun_combiner_scale, 2);
  EXPECT_EQ(p.lit_cube.table.size, ps.sun_cube_size);
  const LitCube fresh = bake_lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, p.exposure,
                                      ps.sun_cube_size, sun_cube_directions(ps.sun_cube_size));
  EXPECT_EQ(p.lit_cube.table.rgba, fresh.table.rgba);
  EXPECT_EQ(p.lit_cube.scale, fresh.scale);
  ps.legacy_one_pass = false;
  EXPECT_FALSE(plan_frame(scene, scene.camera, ps).legacy_one_pass());
  ps.legacy_one_pass = true;
  ps.target = PlanTarget::kModern;
  EXPECT_FALSE(plan_frame(scene, scene.camera, ps).legacy_one_pass());
  ps.target = PlanTarget::kLegacy;
  Scene bright = scene;
  bright.sun.intensity *= 8.0f;  // the cube could clip the sun: two passes
  const FramePlan b = plan_frame(bright, bright.camera, ps);
  EXPECT_EQ(b.sun_combiner_scale, 4);
  EXPECT_FALSE(b.legacy_one_pass());
}

TEST(LegacyShadowTaps, taps_move_the_lookup_a_texel_each_way_symmetrically) {
  const Scene scene = make_builtin_scene("default").value();
  PlanSettings ps;
  ps.target = PlanTarget::kLegacy;
  EXPECT_EQ(plan_frame(scene, scene.camera, ps).legacy_shadow.tap_planes.size(), 2u);  // default
  ps.legacy_shadow.pcf_taps = 3;  // rounds down
  EXPECT_EQ(plan_frame(scene, scene.camera, ps).legacy_shadow.tap_planes.size(), 2u);
  for (int taps : {2, 4}) {
  ps.legacy_shadow.pcf_taps = taps;
  const LegacyShadowPlan s = plan_frame(scene, scene.camera, ps).legacy_shadow;
  ASSERT_TRUE(s.enabled);
  ASSERT_EQ(s.tap_planes.size(), size_t(taps));
  const float d = ps.legacy_shadow.pcf_offset_texels / float(s.resolution);
  const glm::vec4 eye(0.3f, -0.2f, -5.0f, 1.0f);  // a view-space point
  const float q = glm::dot(s.texgen_planes[3], eye);
  const glm::vec2 uv(glm::dot(s.texgen_planes[0], eye) / q, glm::dot(s.texgen_planes[1], eye) / q);
  glm::vec2 sum(0.0f);
  for (const auto& planes : s.tap_planes) {
    const float tq = glm::dot(planes[3], eye);
    const glm::vec2 t(glm::dot(planes[0], eye) / tq, glm::dot(planes[1], eye) / tq);
    EXPECT_NEAR(std::abs(t.x - uv.x), d, 1e-5f);
    EXPECT_NEAR(std::abs(t.y - uv.y), d, 1e-5f);
    EXPECT_EQ(planes[2], s.texgen_planes[2]);
    sum += t - uv;
  }
  EXPECT_NEAR(sum.x, 0.0f, 1e-5f);  // symmetric about the pixel
  EXPECT_NEAR(sum.y, 0.0f, 1e-5f);
  }
  ps.legacy_shadow.pcf_taps = 1;
  const LegacyShadowPlan one = plan_frame(scene, scene.camera, ps).legacy_shadow;
  ASSERT_EQ(one.tap_planes.size(), 1u);
  EXPECT_EQ(one.tap_planes[0], one.texgen_planes);
}
