// Cascades (core/shadows/cascades.hpp) and their culling (core/base/culling.hpp, core/shadows/shadow_plan.hpp):
// splits, stable fits that move by whole texels, pancaking, and the SoA tests against the
// obvious per-object answer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/shadows/cascades.hpp"
#include "core/base/culling.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::core {
namespace {

Camera test_camera() {
  Camera c;
  c.position = {1.0f, 1.7f, 8.0f};
  c.target = {0.0f, 1.0f, 0.0f};
  c.near = 0.1f;
  c.far = 200.0f;
  return c;
}

const glm::vec3 kSun = glm::normalize(glm::vec3(0.4f, 0.8f, 0.3f));

TEST(Cascades, practical_splits_lerp_log_and_uniform_by_lambda) {
  const std::vector<float> z = practical_splits(0.1f, 80.0f, 3, 0.75f);
  ASSERT_EQ(z.size(), 4u);
  std::printf("splits (lambda 0.75): %.3f %.3f %.3f %.3f\n", z[0], z[1], z[2], z[3]);
  for (int i = 1; i < 3; ++i) {
    const float lg = 0.1f * std::pow(800.0f, i / 3.0f), un = 0.1f + 79.9f * i / 3.0f;
    EXPECT_NEAR(z[i], 0.75f * lg + 0.25f * un, 1e-4f);
  }
  EXPECT_FLOAT_EQ(z[0], 0.1f);
  EXPECT_FLOAT_EQ(z[3], 80.0f);
  const std::vector<float> lg = practical_splits(0.1f, 80.0f, 3, 1.0f);
  EXPECT_NEAR(lg[1] * lg[1], lg[0] * lg[2], 1e-3f);  // logarithmic: a geometric series
}

TEST(Cascades, slice_sphere_holds_every_corner_of_the_slice) {
  const float fov = glm::radians(60.0f), aspect = 4.0f / 3.0f;
  for (glm::vec2 nf : {glm::vec2(0.1f, 3.0f), glm::vec2(3.0f, 15.0f), glm::vec2(15.0f, 80.0f)}) {
    const glm::vec2 s = slice_sphere(fov, aspect, nf.x, nf.y);
    float worst = 0.0f;  // the farthest corner's distance, as a share of the radius
    for (float z : {nf.x, nf.y}) {
      const float y = z * std::tan(fov / 2), x = y * aspect;
      worst = std::max(worst, std::hypot(std::hypot(x, y), z - s.x) / s.y);
    }
    std::printf("slice [%.1f, %.1f]: centre %.3f radius %.3f, farthest corner %.6f r\n", nf.x, nf.y,
                s.x, s.y, worst);
    EXPECT_LE(worst, 1.0f + 1e-5f);
    EXPECT_GE(worst, 1.0f - 1e-5f);  // tight: some corner lies on the sphere
  }
}

// Translation of the cascade's map in texels (x, y), from its matrix.
glm::vec2 offset_texels(const glm::mat4& m, int res) {
  return glm::vec2(m[3].x, m[3].y) * (0.5f * float(res));
}

TEST(Cascades, a_sub_texel_camera_move_shifts_the_map_by_whole_texels) {
  const int res = 512;
  Camera c = test_camera();
  const float aspect = 4.0f / 3.0f;
  const std::vector<float> z = practical_splits(c.near, 80.0f, 3, 0.75f);
  float worst_fraction = 0.0f;
  int moved = 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int cascade = 0; cascade < 3; ++cascade) {
    const CascadeFit a = fit_cascade(c, aspect, kSun, z[cascade], z[cascade + 1], res);
    for (int trial = 0; trial < 200; ++trial) {
      Camera m = c;
      const glm::vec3 step = glm::vec3(u(rng), u(rng), u(rng)) * (0.3f * a.texel_world);
      m.position += step;
      m.target += step + glm::vec3(u(rng), u(rng), u(rng)) * 0.01f;  // and turns a little
      const CascadeFit b = fit_cascade(m, aspect, kSun, z[cascade], z[cascade + 1], res);
      EXPECT_FLOAT_EQ(a.radius, b.radius);
      // Same scale, same rotation: only the translation may differ, by whole texels.
      for (int col = 0; col < 3; ++col)
        EXPECT_NEAR(glm::length(a.view_projection[col] - b.view_projection[col]), 0.0f, 1e-6f);
      const glm::vec2 d =
          offset_texels(b.view_projection, res) - offset_texels(a.view_projection, res);
      for (int k = 0; k < 2; ++k)
        worst_fraction = std::max(worst_fraction, std::abs(d[k] - std::round(d[k])));
      moved += glm::length(d) > 0.5f;
    }
  }
  std::printf("600 sub-texel moves: %d shifted the map, worst fraction of a texel %.2e\n", moved,
              worst_fraction);
  EXPECT_LT(worst_fraction, 2e-3f);
  EXPECT_GT(moved, 0);  // the snapping does follow the camera
}

TEST(Cascades, pancaking_puts_the_near_plane_on_the_sphere_and_the_slice_inside) {
  const Camera c = test_camera();
  const float aspect = 4.0f / 3.0f;
  const CascadeFit f = fit_cascade(c, aspect, kSun, 3.0f, 15.0f, 512);
  const glm::mat4 view = glm::lookAt(c.position, c.target, c.up);
  const glm::mat4 inv = glm::inverse(view);
  float zmin = 1e9f, zmax = -1e9f, xymax = 0.0f;
  for (float d : {3.0f, 15.0f}) {
    for (int corner = 0; corner < 4; ++corner) {
      const float y = d * std::tan(glm::radians(c.fov_y_deg) / 2) * ((corner & 1) ? 1.f : -1.f);
      const float x = std::abs(y) * aspect * ((corner & 2) ? 1.f : -1.f);
      const glm::vec4 clip = f.view_projection * inv * glm::vec4(x, y, -d, 1.0f);
      zmin = std::min(zmin, clip.z);
      zmax = std::max(zmax, clip.z);
      xymax = std::max({xymax, std::abs(clip.x), std::abs(clip.y)});
    }
  }
  std::printf(
      "slice corners in the cascade: |x|,|y| <= %.3f, z in [%.3f, %.3f]; depth range %.2f m"
      " = diameter %.2f m\n",
      xymax, zmin, zmax, f.depth_range, 2 * f.radius);
  EXPECT_LE(xymax, 1.0f);
  EXPECT_GE(zmin, -1.0f);
  EXPECT_LE(zmax, 1.0f);
  EXPECT_FLOAT_EQ(f.depth_range, 2 * f.radius);
  // A caster 50 m up-sun of the slice lies in front of the near plane: clamped, not culled.
  const glm::vec3 centre = glm::vec3(inv * glm::vec4(0, 0, -9.0f, 1));
  const glm::vec4 tall = f.view_projection * glm::vec4(centre + kSun * 50.0f, 1.0f);
  EXPECT_LT(tall.z, -1.0f);
  const Frustum casters = frustum_from_matrix(f.view_projection, true);
  BoundsSoA b;
  b.push({centre + kSun * 50.0f - 0.5f, centre + kSun * 50.0f + 0.5f});
  uint8_t keep = 1;
  EXPECT_EQ(cull_spheres(b, casters, &keep), 1u);
}

TEST(Culling, soa_sphere_and_box_tests_agree_with_the_plain_answer) {
  const Camera c = test_camera();
  const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.1f, 100.0f) *
                       glm::lookAt(c.position, c.target, c.up);
  const Frustum f = frustum_from_matrix(vp);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-60.0f, 60.0f), s(0.05f, 3.0f);
  BoundsSoA b;
  std::vector<Bounds> boxes;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 p(u(rng), u(rng) * 0.2f, u(rng)), e(s(rng), s(rng), s(rng));
    boxes.push_back({p - e, p + e});
    b.push(boxes.back());
  }
  std::vector<uint8_t> ks(b.size(), 1), kb(b.size(), 1);
  const size_t ns = cull_spheres(b, f, ks.data());
  const size_t nb = cull_boxes(b, f, kb.data());
  int mismatch_s = 0, mismatch_b = 0, box_in_sphere_out = 0;
  for (size_t i = 0; i < b.size(); ++i) {
    bool sphere_in = true, box_in = true;
    const glm::vec3 cc = boxes[i].center();
    const float r = 0.5f * glm::length(boxes[i].max - boxes[i].min);
    for (int p = 0; p < f.count; ++p) {
      const glm::vec4 q = f.planes[p];
      sphere_in &= glm::dot(glm::vec3(q), cc) + q.w >= -r;
      const glm::vec3 pv(q.x >= 0 ? boxes[i].max.x : boxes[i].min.x,
                         q.y >= 0 ? boxes[i].max.y : boxes[i].min.y,
                         q.z >= 0 ? boxes[i].max.z : boxes[i].min.z);
      box_in &= glm::dot(glm::vec3(q), pv) + q.w >= 0;
    }
    mismatch_s += sphere_in != bool(ks[i]);
    mismatch_b += box_in != bool(kb[i]);
    box_in_sphere_out += box_in && !sphere_in;
  }
  std::printf("20000 objects: %zu spheres and %zu boxes kept; mismatches %d / %d\n", ns, nb,
              mismatch_s, mismatch_b);
  EXPECT_EQ(mismatch_s, 0);
  EXPECT_EQ(mismatch_b, 0);
  EXPECT_EQ(box_in_sphere_out, 0);  // the sphere holds the box: never tighter
  EXPECT_GT(ns, 100u);
  EXPECT_LT(ns, 19000u);
}

TEST(Culling, contribution_culls_by_projected_size) {
  BoundsSoA b;
  b.push({glm::vec3(-0.05f), glm::vec3(0.05f)});  // radius 0.0866
  b.push({glm::vec3(-1.0f), glm::vec3(1.0f)});    // radius 1.732
  uint8_t k[2] = {1, 1};
  // A 512-texel cascade 20 m wide: 3.9 cm texels; the small box is 4.4 texels across.
  EXPECT_EQ(cull_small_ortho(b, 20.0f / 512, 5.0f, k), 1u);
  EXPECT_EQ(k[0], 0);
  uint8_t m[2] = {1, 1};
  // 480 px high at 60 degrees: 415.7 px per unit of tan; 100 m away the small one is 0.72 px.
  EXPECT_EQ(cull_small_perspective(b, glm::vec3(0, 0, 100), 415.7f, 1.0f, m), 1u);
  EXPECT_EQ(m[0], 0);
  uint8_t near_keep[2] = {1, 1};
  EXPECT_EQ(cull_small_perspective(b, glm::vec3(0, 0, 50), 415.7f, 1.0f, near_keep), 2u);
}

TEST(ShadowPlan, every_object_is_counted_once_per_cascade_in_the_town) {
  const Scene town = make_builtin_scene("town?blocks=16").value();
  PlanSettings ps;
  const FramePlan p = plan_frame(town, town.camera, ps);
  ASSERT_TRUE(p.shadows.enabled);
  ASSERT_EQ(p.shadows.cascades.size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    const ShadowCascadePlan& k = p.shadows.cascades[c];
    std::printf(
        "cascade %zu [%.2f, %.2f] m, texel %.3f m: drawn %d, frustum %d, contribution %d, "
        "alternation %d\n",
        c + 1, k.near_split, k.far_split, k.texel_world, k.drawn, k.removed_frustum,
        k.removed_contribution, k.removed_alternation);
    EXPECT_EQ(k.drawn + k.removed_frustum + k.removed_contribution + k.removed_alternation,
              int(town.objects.size()));
  }
  // Every cascade draws: they split the depths from the nearest object the view keeps to the
  // town's far corner (settings.shadows.max_distance), not the air in front of the camera.
  for (size_t c = 0; c < 3; ++c) EXPECT_GT(p.shadows.cascades[c].drawn, 0) << "cascade " << c + 1;
  EXPECT_GT(p.shadows.cascades[2].removed_contribution, 0);
  PlanSettings off;
  off.shadows.enabled = false;
  EXPECT_TRUE(plan_frame(town, town.camera, off).shadows.cascades.empty());
}

// The cascades' contribution test counts pixels of the game's 720-line frame: a house spanning
// 30 px there keeps its shadow in a thumbnail too, and a crate under 5 px is dropped from
// every cascade whatever the frame.
TEST(ShadowPlan, cascade_contribution_counts_pixels_of_a_720_line_frame_at_any_frame_size) {
  const Scene town = make_builtin_scene("town?blocks=16&seed=1").value();
  PlanSettings small, large;
  small.width = 240;
  small.height = 180;
  large.width = 1920;
  large.height = 1440;
  const FramePlan a = plan_frame(town, town.camera, small);
  const FramePlan b = plan_frame(town, town.camera, large);
  ASSERT_EQ(a.shadows.cascades.size(), b.shadows.cascades.size());
  for (size_t c = 0; c < a.shadows.cascades.size(); ++c) {
    EXPECT_EQ(a.shadows.cascades[c].casters, b.shadows.cascades[c].casters) << "cascade " << c + 1;
    EXPECT_GT(a.shadows.cascades[c].removed_contribution, 0) << "cascade " << c + 1;
  }
  // Every object whose sphere spans at least 25 px of 720 lines stays in every cascade whose
  // frustum holds it: none of the town's buildings loses its shadow to the rule.
  const BoundsSoA bounds = object_bounds(town);
  const float ppu = kContributionLines / (2.0f * std::tan(glm::radians(town.camera.fov_y_deg) * 0.5f));
  std::vector<uint8_t> big(bounds.size(), 1);
  cull_small_perspective(bounds, town.camera.position, ppu, 25.0f, big.data());
  for (size_t c = 0; c < a.shadows.cascades.size(); ++c) {
    std::vector<uint8_t> frustum(bounds.size(), 1);
    Frustum f = frustum_from_matrix(a.shadows.cascades[c].view_projection, true);
    cull_spheres(bounds, f, frustum.data());
    cull_boxes(bounds, f, frustum.data());
    const std::vector<int>& kept = a.shadows.cascades[c].casters;
    for (size_t i = 0; i < bounds.size(); ++i) {
      if (big[i] && frustum[i]) {
        EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), int(i))) << "object " << i;
      }
    }
  }
}

}  // namespace
TEST(ShadowPlan, cascades_split_from_the_nearest_visible_object_to_max_distance) {
  const Scene town = make_builtin_scene("town").value();
  const FramePlan p = plan_frame(town, town.camera, PlanSettings{});
  // The nearest kept object's near side, in view depth (its bounding sphere).
  float nearest = 1e30f;
  const BoundsSoA b = object_bounds(town);
  for (const DrawItem& d : p.draws) {
    if (!d.main_visible) continue;
    const glm::vec3 c(b.cx[d.object], b.cy[d.object], b.cz[d.object]);
    nearest = std::min(nearest, -(p.view * glm::vec4(c, 1.0f)).z - b.radius[d.object]);
  }
  const float far = town.settings.shadow_max_distance;
  std::printf(
      "town: nearest kept object at %.2f m; cascades [%.2f, %.2f] [%.2f, %.2f] [%.2f, %.2f]; "
      "max_distance %.2f m\n",
      nearest, p.shadows.cascades[0].near_split, p.shadows.cascades[0].far_split,
      p.shadows.cascades[1].near_split, p.shadows.cascades[1].far_split,
      p.shadows.cascades[2].near_split, p.shadows.cascades[2].far_split, far);
  EXPECT_GT(nearest, 20.0f);  // the camera flies above the town's corner
  EXPECT_LE(p.shadows.cascades[0].near_split, nearest);
  EXPECT_GE(p.shadows.cascades[0].near_split, 0.875f * nearest);  // rounded down by <= 1/8
  EXPECT_NEAR(p.shadows.cascades[2].far_split, far, 1e-3f * far);
  // A scene that says nothing: 80 m, from the camera's near when an object is that close.
  const Scene def = make_builtin_scene("default").value();
  const FramePlan q = plan_frame(def, def.camera, PlanSettings{});
  EXPECT_FLOAT_EQ(q.shadows.cascades[0].near_split, def.camera.near);
  EXPECT_FLOAT_EQ(q.shadows.cascades[2].far_split, std::min(80.0f, def.camera.far));
}

}  // namespace twinlight::core
