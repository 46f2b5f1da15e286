// shadow_reference (core/reference/shadow_truth.hpp) against the closed form: a unit box on a floor casts
// the convex hull of its base and its top projected along the sun; the ray-cast reference must
// agree with that polygon on every floor pixel away from its edge, for three sun angles.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/plan/frame_plan.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/reference/shadow_truth.hpp"

namespace twinlight::core {
namespace {

Scene box_on_floor(const glm::vec3& sun_from) {
  Scene s;
  s.source = "test:box_on_floor";
  s.materials.push_back({"grey", glm::vec3(0.5f)});
  s.meshes.push_back(make_box({30.0f, 1.0f, 30.0f}));
  s.objects.push_back({"Floor", 0, 0, glm::translate(glm::mat4(1.0f), {0, -0.5f, 0})});
  s.meshes.push_back(make_box({1.0f, 1.0f, 1.0f}));
  s.objects.push_back({"Box", 1, 0, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0})});
  s.sun.from = glm::normalize(sun_from);
  s.camera.position = {0.3f, 6.0f, 2.0f};  // high above: the shadow is seen on every side
  s.camera.target = {0.0f, 0.0f, -0.2f};
  return s;
}

double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Counter-clockwise convex hull (Andrew's monotone chain).
std::vector<glm::dvec2> hull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(),
            [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<glm::dvec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

bool inside(const std::vector<glm::dvec2>& poly, const glm::dvec2& q) {
  for (size_t i = 0; i < poly.size(); ++i) {
    if (cross2(poly[i], poly[(i + 1) % poly.size()], q) < 0) return false;
  }
  return true;
}

// The box's shadow on y = 0, in (x, z).
std::vector<glm::dvec2> shadow_polygon(const glm::vec3& sun) {
  std::vector<glm::dvec2> pts;
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 c((i & 1) ? 0.5 : -0.5, 1.0, (i & 2) ? 0.5 : -0.5);
    pts.push_back({c.x, c.z});
    const glm::dvec3 l(sun);
    pts.push_back({c.x - l.x * c.y / l.y, c.z - l.z * c.y / l.y});
  }
  return hull(pts);
}

TEST(ShadowReference, box_on_a_floor_matches_the_analytic_shadow_polygon) {
  const glm::vec3 suns[] = {{0.45f, 0.8f, 0.35f}, {-0.3f, 0.5f, 0.6f}, {0.9f, 0.35f, -0.2f}};
  for (const glm::vec3& sun_from : suns) {
    const Scene scene = box_on_floor(sun_from);
    PlanSettings ps;
    ps.width = 640;
    ps.height = 480;
    const FramePlan plan = plan_frame(scene, scene.camera, ps);
    const ShadowReference ref = shadow_reference(scene, plan);
    const std::vector<glm::dvec2> poly = shadow_polygon(scene.sun.from);
    const glm::mat4 to_world = glm::inverse(plan.view);
    const glm::vec3 eye = glm::vec3(to_world[3]);
    // The floor point seen at window position (x, y), or nothing when the ray misses y = 0.
    auto floor_at = [&](float x, float y, glm::dvec2* q, float* depth) {
      const glm::vec4 v =
          plan.inverse_projection * glm::vec4(x / ps.width * 2 - 1, 1 - y / ps.height * 2, 1, 1);
      const glm::vec3 dv = glm::normalize(glm::vec3(v) / v.w);
      const glm::vec3 d = glm::mat3(to_world) * dv;
      if (d.y >= 0.0f) return false;
      const float t = -eye.y / d.y;
      *q = glm::dvec2(eye.x + t * d.x, eye.z + t * d.z);
      if (depth) *depth = t * -dv.z;
      return true;
    };
    int floor = 0, shadowed = 0, wrong = 0, band = 0;
    for (int y = 0; y < ps.height; ++y) {
      for (int x = 0; x < ps.width; ++x) {
        const size_t i = size_t(y) * ps.width + x;
        glm::dvec2 q;
        float depth = 0.0f;
        if (!floor_at(x + 0.5f, y + 0.5f, &q, &depth)) continue;
        if (std::abs(ref.depth.data[i] - depth) > 1e-3f * depth) continue;  // the box hides it
        const bool in = inside(poly, q);
        bool edge = false;  // a 1 px band: the closed form changes within a pixel's reach
        for (int k = 0; k < 4 && !edge; ++k) {
          glm::dvec2 c;
          if (floor_at(x + 0.5f + ((k & 1) ? 1.0f : -1.0f), y + 0.5f + ((k & 2) ? 1.0f : -1.0f), &c,
                       nullptr))
            edge = inside(poly, c) != in;
        }
        if (edge) {
          ++band;
          continue;
        }
        ++floor;
        shadowed += in;
        wrong += (ref.visibility.data[i] < 0.5f) != in;
      }
    }
    std::printf(
        "sun (%.2f %.2f %.2f): %d floor px (%d in the polygon, %d in the 1 px band), %d "
        "disagree\n",
        scene.sun.from.x, scene.sun.from.y, scene.sun.from.z, floor, shadowed, band, wrong);
    EXPECT_GT(shadowed, 1000);
    EXPECT_EQ(wrong, 0);
  }
}

TEST(ShadowReference, background_pixels_are_marked_by_zero_depth_and_read_lit) {
  Scene scene = box_on_floor({0.45f, 0.8f, 0.35f});
  scene.camera.position = {0.0f, 1.0f, 8.0f};
  scene.camera.target = {0.0f, 1.5f, 0.0f};  // the horizon: sky in the upper part
  PlanSettings ps;
  ps.width = 64;
  ps.height = 48;
  const ShadowReference ref = shadow_reference(scene, plan_frame(scene, scene.camera, ps));
  int sky = 0, sky_lit = 0;
  for (size_t i = 0; i < ref.depth.data.size(); ++i) {
    if (ref.depth.data[i] != 0.0f) continue;
    ++sky;
    sky_lit += ref.visibility.data[i] == 1.0f;
  }
  std::printf("%d background px, %d of them read 1\n", sky, sky_lit);
  EXPECT_GT(sky, 64 * 10);
  EXPECT_EQ(sky, sky_lit);
}

}  // namespace
}  // namespace twinlight::core

namespace twinlight::core {
namespace {

TEST(ShadowAgreement, counts_disagreement_away_from_edges_and_leaves_the_band_out) {
  const int w = 100, h = 100;
  Aov lit{1, std::vector<float>(w * h, 1.0f)}, square = lit,
                                               depth{1, std::vector<float>(w * h, 1.0f)};
  for (int y = 30; y < 70; ++y)
    for (int x = 30; x < 70; ++x) square.data[y * w + x] = 0.0f;
  const ShadowAgreement r = shadow_agreement(lit, depth, square, depth, w, h, 3);
  // The square's edge band: 3 px either side of its border (46^2 - 34^2 px); inside, 34^2 differ.
  std::printf("compared %zu, agree %zu, near an edge %zu, shadowed in b %zu\n", r.pixels, r.agree,
              r.near_edge, r.shadowed_b);
  EXPECT_EQ(r.near_edge, size_t(46 * 46 - 34 * 34));
  EXPECT_EQ(r.pixels - r.agree, size_t(34 * 34));
  EXPECT_EQ(r.shadowed_b, size_t(34 * 34));
}

}  // namespace
}  // namespace twinlight::core
