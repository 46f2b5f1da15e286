// The modern sun shadow: cascades, 4x4 PCF with receiver-plane bias, through the 5x5
// bilateral filter. Against the analytic shadow of a box on a floor: the mask's error outside a
// 3 px band around the exact edge, acne on a plane at 75 degrees to the sun, and contact at the
// box's foot (no peter-panning). Every figure is printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene_io/image_io.hpp"
#include "core/base/mesh_builder.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;
const glm::vec3 kBoxMin(-0.5f, 0.0f, -0.5f), kBoxMax(0.5f, 1.0f, 0.5f);

glm::vec3 sun_from(float elevation_deg, float azimuth_deg) {
  const float e = glm::radians(elevation_deg), a = glm::radians(azimuth_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

core::Scene floor_scene(bool with_box, glm::vec3 sun) {
  core::Scene s = default_scene();
  s.meshes.clear();
  s.objects.clear();
  s.volumes.clear();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  s.camera.position = {0.0f, 4.0f, 6.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.up = {0.0f, 1.0f, 0.0f};
  s.camera.fov_y_deg = 50.0f;
  s.camera.near = 0.1f;
  s.camera.far = 50.0f;
  s.sun.from = glm::normalize(sun);
  s.meshes.push_back(core::make_box({40.0f, 0.2f, 40.0f}));
  s.objects.push_back({"floor", 0, 0, glm::translate(glm::mat4(1), {0, -0.1f, 0})});
  if (with_box) {
    s.meshes.push_back(core::make_box(kBoxMax - kBoxMin));
    s.objects.push_back({"box", 1, 0, glm::translate(glm::mat4(1), 0.5f * (kBoxMin + kBoxMax))});
  }
  ++s.geometry_revision;
  return s;
}

struct FloorPixels {
  std::vector<int> floor;        // 1 where the pixel sees the floor (y = 0)
  std::vector<int> exact;        // 1 lit, 0 shadowed by the box (analytic), -1 not floor
  std::vector<glm::vec3> world;  // the floor point under the pixel
  std::vector<int> band;         // 1 where a floor pixel within 3 px has the other exact value
};

bool ray_hits_box(glm::vec3 o, glm::vec3 d) {
  float t0 = 1e-4f, t1 = 1e30f;
  for (int k = 0; k < 3; ++k) {
    const float inv = 1.0f / d[k];
    float a = (kBoxMin[k] - o[k]) * inv, b = (kBoxMax[k] - o[k]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// The exact answer per pixel: the camera ray through the pixel centre meets the plane y = 0; the
// pixel is floor when the rendered depth agrees (the box is not in front); shadowed when the ray
// from there toward the sun meets the box.
FloorPixels classify(const core::Scene& s, const core::FramePlan& plan, const core::Aov& depth,
                     bool with_box) {
  FloorPixels f;
  f.floor.assign(kW * kH, 0);
  f.exact.assign(kW * kH, -1);
  f.world.assign(kW * kH, glm::vec3(0));
  const glm::mat4 inv_view = glm::inverse(plan.view);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const glm::vec4 v = plan.inverse_projection *
                          glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
      const glm::vec3 dir_view = glm::normalize(glm::vec3(v) / v.w);
      const glm::vec3 dir = glm::mat3(inv_view) * dir_view;
      if (dir.y >= -1e-4f) continue;
      const float t = -s.camera.position.y / dir.y;
      const glm::vec3 p = s.camera.position + t * dir;
      const float z = t * -dir_view.z;  // view depth of the floor point
      const int i = y * kW + x;
      if (std::abs(depth.data[i] - z) > 0.01f * z || std::abs(p.x) > 19 || std::abs(p.z) > 19)
        continue;
      f.floor[i] = 1;
      f.world[i] = p;
      f.exact[i] = (with_box && ray_hits_box(p, s.sun.from)) ? 0 : 1;
    }
  }
  f.band.assign(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int i = y * kW + x;
      for (int dy = -3; dy <= 3 && f.floor[i] && !f.band[i]; ++dy) {
        for (int dx = -3; dx <= 3; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= kW || yy >= kH || dx * dx + dy * dy > 9) continue;
          const int e = f.exact[yy * kW + xx];
          if (e >= 0 && e != f.exact[i]) f.band[i] = 1;
        }
      }
    }
  }
  return f;
}

core::Frame render(const core::Scene& s, core::FramePlan* plan_out, const char* name) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  *plan_out = core::plan_frame(s, s.camera, ps);
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  core::Frame f = render_or_fail(session, *plan_out, {"shadow", "depth"});
  if (f.aovs.count(core::AovId::kShadow)) {  // the mask, for a reader of a failure: TWINLIGHT_OUT/NAME.exr
    std::filesystem::create_directories(TWINLIGHT_OUT);
    (void)core::write_exr(std::string(TWINLIGHT_OUT) + "/" + name + ".exr", kW, kH,
                          f.aovs.at(core::AovId::kShadow));
  }
  return f;
}

TEST(ModernShadow, box_on_a_floor_matches_the_exact_shadow_outside_a_3px_band) {
  const glm::vec2 suns[3] = {{60.0f, 150.0f}, {45.0f, 200.0f}, {35.0f, 250.0f}};
  for (glm::vec2 sun : suns) {
    const core::Scene s = floor_scene(true, sun_from(sun.x, sun.y));
    core::FramePlan plan;
    const core::Frame f = render(s, &plan, ("shadow_box_" + std::to_string(int(sun.x))).c_str());
    ASSERT_EQ(f.aovs.count(core::AovId::kShadow), 1u);
    const std::vector<float>& mask = f.aovs.at(core::AovId::kShadow).data;
    const FloorPixels fp = classify(s, plan, f.aovs.at(core::AovId::kDepth), true);
    int counted = 0, wrong = 0, shadowed = 0, band = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const int i = y * kW + x;
        if (!fp.floor[i]) continue;
        if (fp.band[i]) {
          ++band;
          continue;
        }
        ++counted;
        shadowed += fp.exact[i] == 0;
        wrong += std::abs(mask[i] - float(fp.exact[i])) > 0.5f;
      }
    }
    const double share = counted ? double(wrong) / counted : 1.0;
    std::printf(
        "sun elevation %.0f azimuth %.0f: %d floor pixels outside the band (%d shadowed), "
        "%d in the band; wrong %d = %.3f %%\n",
        sun.x, sun.y, counted, shadowed, band, wrong, 100.0 * share);
    EXPECT_GT(counted, 20000);
    EXPECT_GT(shadowed, 300);
    EXPECT_LE(share, 0.02);
  }
}

TEST(ModernShadow, a_plane_at_75_degrees_to_the_sun_shows_no_acne) {
  // The floor's normal is +Y: a sun 15 degrees above the horizon is 75 degrees off the normal.
  for (float azimuth : {150.0f, 200.0f, 250.0f}) {
    const core::Scene s = floor_scene(false, sun_from(15.0f, azimuth));
    core::FramePlan plan;
    const core::Frame f = render(s, &plan, ("shadow_acne_" + std::to_string(int(azimuth))).c_str());
    const std::vector<float>& mask = f.aovs.at(core::AovId::kShadow).data;
    const FloorPixels fp = classify(s, plan, f.aovs.at(core::AovId::kDepth), false);
    int n = 0, lit = 0;
    float lowest = 1.0f;
    for (int i = 0; i < kW * kH; ++i) {
      if (!fp.floor[i]) continue;
      ++n;
      lit += mask[i] >= 0.9f;
      lowest = std::min(lowest, mask[i]);
    }
    const double share = n ? double(lit) / n : 0.0;
    std::printf(
        "plane at 75 degrees to the sun (azimuth %.0f): %d pixels, %.3f %% >= 0.9, "
        "lowest %.3f\n",
        azimuth, n, 100.0 * share, lowest);
    EXPECT_GT(n, 40000);
    EXPECT_GE(share, 0.995);
  }
}

TEST(ModernShadow, the_shadow_meets_the_box_foot_within_2px) {
  const glm::vec2 suns[3] = {{60.0f, 150.0f}, {45.0f, 200.0f}, {35.0f, 250.0f}};
  for (glm::vec2 sun : suns) {
    const core::Scene s = floor_scene(true, sun_from(sun.x, sun.y));
    core::FramePlan plan;
    const core::Frame f = render(s, &plan, ("shadow_foot_" + std::to_string(int(sun.x))).c_str());
    const std::vector<float>& mask = f.aovs.at(core::AovId::kShadow).data;
    const FloorPixels fp = classify(s, plan, f.aovs.at(core::AovId::kDepth), true);
    // Foot pixels: floor within 2 cm of the box's footprint, exactly shadowed, and not within
    // 3 px of the shadow's exact side edges (there the mask is 0.5 by design, not detached).
    int feet = 0, worst = 0;
    double sum = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const int i = y * kW + x;
        if (!fp.floor[i] || fp.exact[i] != 0 || fp.band[i]) continue;
        const glm::vec3 p = fp.world[i];
        const float ox = std::max({kBoxMin.x - p.x, 0.0f, p.x - kBoxMax.x});
        const float oz = std::max({kBoxMin.z - p.z, 0.0f, p.z - kBoxMax.z});
        if (std::hypot(ox, oz) > 0.02f) continue;
        ++feet;
        int gap = 99;  // px to the nearest floor pixel the mask shadows
        for (int dy = -4; dy <= 4; ++dy) {
          for (int dx = -4; dx <= 4; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= kW || yy >= kH || !fp.floor[yy * kW + xx]) continue;
            if (mask[yy * kW + xx] < 0.5f)
              gap = std::min(gap, std::max(std::abs(dx), std::abs(dy)));
          }
        }
        worst = std::max(worst, gap);
        sum += gap;
      }
    }
    std::printf(
        "sun elevation %.0f azimuth %.0f: %d foot pixels, gap to the shadow mean %.2f px, "
        "worst %d px\n",
        sun.x, sun.y, feet, feet ? sum / feet : 0.0, worst);
    EXPECT_GT(feet, 10);
    EXPECT_LE(worst, 2);
  }
}

}  // namespace
