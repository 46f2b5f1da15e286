// Ambient volumes on both backends against the closed form (core::volumes_blend) at pixel
// centres, the dark rig's 4 coefficients, and the legacy path's error against tessellation.
#include <cmath>
#include <cstdio>

#include "core/scene_io/builtin_scene.hpp"
#include "core/reference/consistency.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/sh/rig.hpp"
#include "core/sh/volume.hpp"
#include "gl_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 256, kH = 192;
const std::vector<std::string> kAovs = {"ambient", "direct", "normal", "depth", "volume"};

// A floor and two crates, every face cut into cells of `cell` metres, lit by builtin:default's
// rigs.
core::Scene volume_scene(float cell, std::vector<core::Volume> volumes) {
  core::Scene s = default_scene();
  s.meshes.clear();
  s.objects.clear();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  auto add = [&](const std::string& name, glm::vec3 size, glm::mat4 m) {
    s.meshes.push_back(core::make_box_tessellated(size, cell));
    s.objects.push_back({name, int(s.meshes.size() - 1), 0, m});
  };
  add("floor", {8, 0.2f, 8}, glm::translate(glm::mat4(1), {0, -0.1f, 0}));
  add("crate_a", {1.6f, 1.6f, 1.6f}, glm::translate(glm::mat4(1), {-1.2f, 0.8f, -0.5f}));
  add("crate_b", {1.2f, 2.4f, 1.2f},
      glm::rotate(glm::translate(glm::mat4(1), {1.4f, 1.2f, 0.3f}), 0.6f, glm::vec3(0, 1, 0)));
  s.camera.position = {0.5f, 3.2f, 6.5f};
  s.camera.target = {0, 0.6f, 0};
  s.volumes = std::move(volumes);
  ++s.geometry_revision;
  return s;
}

core::Volume sphere(glm::vec3 c, float r, float falloff) {
  core::Volume v;
  v.center = c;
  v.size = glm::vec3(2 * r);
  v.falloff_start = falloff;
  return v;
}

core::Volume box(glm::vec3 c, glm::vec3 size, glm::vec3 rot, float falloff) {
  core::Volume v;
  v.shape = core::Volume::Shape::kBox;
  v.center = c;
  v.size = size;
  v.rotation_deg = rot;
  v.falloff_start = falloff;
  return v;
}

// World position at each pixel centre from a linear-depth AOV; blend = 0 where nothing was hit.
std::vector<float> closed_form(const core::Scene& s, const core::FramePlan& plan,
                               const core::Aov& depth) {
  std::vector<float> out(depth.data.size(), -1.0f);
  const glm::mat4 inv_view = glm::inverse(plan.view);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float z = depth.data[y * kW + x];
      if (z <= 0.0f) continue;
      const glm::vec4 v = plan.inverse_projection *
                          glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
      const glm::vec3 dir = glm::vec3(v) / v.w;
      const glm::vec3 p_view = dir * (z / -dir.z);
      out[y * kW + x] = core::volumes_blend(s.volumes, glm::vec3(inv_view * glm::vec4(p_view, 1)));
    }
  }
  return out;
}

struct Errors {
  double mean = 0, max = 0;
  size_t n = 0;
};

// Mean |rendered - closed form| over covered pixels where either is above 0.
Errors error_of(const core::Aov& rendered, const std::vector<float>& truth) {
  Errors e;
  for (size_t p = 0; p < truth.size(); ++p) {
    if (truth[p] < 0.0f || (truth[p] == 0.0f && rendered.data[p] == 0.0f)) continue;
    const double d = std::abs(rendered.data[p] - truth[p]);
    e.mean += d;
    e.max = std::max(e.max, d);
    ++e.n;
  }
  if (e.n) e.mean /= e.n;
  return e;
}

struct Case {
  const char* name;
  std::vector<core::Volume> volumes;
  bool camera_inside = false;
};

std::vector<Case> cases() {
  return {
      {"sphere_falloff_0", {sphere({0, 0.5f, 0}, 2.5f, 0.0f)}},
      {"sphere_falloff_0_5", {sphere({0, 0.5f, 0}, 2.5f, 0.5f)}},
      {"sphere_falloff_0_85", {sphere({0, 0.5f, 0}, 2.5f, 0.85f)}},
      {"rotated_non_uniform_box", {box({0.3f, 0.5f, 0}, {5, 2, 2.5f}, {10, 35, -5}, 0.5f)}},
      {"overlapping_volumes",
       {sphere({-1.2f, 0.3f, 0}, 2, 0.3f), box({1.2f, 0.6f, 0}, {3, 3, 3}, {0, 20, 0}, 0.2f)}},
      {"camera_inside", {sphere({0.5f, 3.2f, 6.5f}, 8.0f, 0.0f)}, true},
  };
}

struct Rendered {
  core::FramePlan plan;
  core::Frame modern, legacy;
};

Rendered render_both(const core::Scene& s) {
  Rendered r;
  r.plan = plan_for(s, kW, kH);
  platform::Session m = open_or_fail("modern", "egl", kW, kH);
  r.modern = render_or_fail(m, r.plan, kAovs);
  platform::Session l = open_or_fail("legacy", "osmesa", kW, kH);
  r.legacy = render_or_fail(l, r.plan, kAovs);
  return r;
}

TEST(Volumes, volume_aov_matches_the_closed_form_on_both_backends) {
  for (const Case& c : cases()) {
    const core::Scene s = volume_scene(0.2f, c.volumes);
    const Rendered r = render_both(s);
    const std::vector<float> truth = closed_form(s, r.plan, r.modern.aovs.at(core::AovId::kDepth));
    const Errors em = error_of(r.modern.aovs.at(core::AovId::kVolume), truth);
    const Errors el = error_of(r.legacy.aovs.at(core::AovId::kVolume), truth);
    std::printf(
        "[volume %-24s] modern mean %.5f max %.4f | legacy (0.2 m cells) mean %.5f max %.4f | %zu "
        "px\n",
        c.name, em.mean, em.max, el.mean, el.max, em.n);
    EXPECT_GT(em.n, 2000u) << c.name;
    EXPECT_LE(em.mean, 0.01) << c.name;
    EXPECT_LE(el.mean, 0.03) << c.name;
  }
}

TEST(Volumes, default_scene_indoor_volume_matches_the_closed_form) {
  const core::Scene& s = default_scene();
  const Rendered r = render_both(s);
  const std::vector<float> truth = closed_form(s, r.plan, r.modern.aovs.at(core::AovId::kDepth));
  const Errors em = error_of(r.modern.aovs.at(core::AovId::kVolume), truth);
  const Errors el = error_of(r.legacy.aovs.at(core::AovId::kVolume), truth);
  std::printf(
      "[volume builtin:default] modern mean %.5f max %.4f | legacy mean %.5f max %.4f | %zu px\n",
      em.mean, em.max, el.mean, el.max, em.n);
  EXPECT_GT(em.n, 1000u);
  EXPECT_LE(em.mean, 0.01);
  EXPECT_LE(el.mean, 0.03);
  const core::ConsistencyReport c = core::compare_backends(r.modern, r.legacy);
  std::printf("[consistency with volumes] %s\n", c.summary().c_str());
  EXPECT_GE(c.ambient_front.psnr_db, 40.0);
}

TEST(Volumes, dark_rig_is_evaluated_from_exactly_its_first_four_coefficients) {
  // A volume around everything (blend 1 on every surface) and a dark rig whose band 2 is huge:
  // the ambient must be the 4-coefficient evaluation, on both backends.
  core::Scene s = volume_scene(0.4f, {sphere({0, 0, 0}, 50.0f, 0.9f)});
  core::RigDesc dark;
  std::array<glm::vec3, 9> rad{};
  rad[0] = glm::vec3(0.6f);
  rad[2] = glm::vec3(0.2f, 0.1f, 0.0f);
  for (int i = 4; i < 9; ++i) rad[i] = glm::vec3(3.0f);  // band 2: would dominate if used
  dark.sh9_radiance = rad;
  s.dark_rig = dark;
  const Rendered r = render_both(s);
  const core::Sh4 dark4 = r.plan.dark_sh_view;
  const core::Sh9 dark9 = core::rig_to_sh(s.dark_rig, glm::mat3(r.plan.view));
  double worst_m = 0, worst_l = 0, band2_effect = 0;
  size_t n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (r.modern.aovs.at(core::AovId::kDepth).data[y * kW + x] <= 0) continue;
      const glm::vec3 nrm = rgb_at(r.modern.aovs.at(core::AovId::kNormal), kW, x, y);
      const glm::vec3 expect = core::sh_eval(dark4, nrm);
      worst_m = std::max(
          worst_m, double(glm::length(rgb_at(r.modern.aovs.at(core::AovId::kAmbient), kW, x, y) - expect)));
      worst_l = std::max(
          worst_l, double(glm::length(rgb_at(r.legacy.aovs.at(core::AovId::kAmbient), kW, x, y) - expect)));
      band2_effect =
          std::max(band2_effect, double(glm::length(core::sh_eval(dark9, nrm) - expect)));
      ++n;
    }
  }
  std::printf(
      "dark rig: |ambient - 4-coefficient eval| modern %.2e, legacy %.4f; band 2 would add up to "
      "%.3f (%zu px)\n",
      worst_m, worst_l, band2_effect, n);
  EXPECT_GT(band2_effect, 0.5);  // the test can tell: band 2 is far from negligible
  EXPECT_LT(worst_m, 1e-4);
  EXPECT_LT(worst_l, 0.02);
}

TEST(Volumes, legacy_error_falls_with_tessellation) {
  const std::vector<core::Volume> v = {box({0.3f, 0.5f, 0}, {5, 2, 2.5f}, {10, 35, -5}, 0.5f)};
  double at_02 = 0, at_16 = 0;
  for (float cell : {1.6f, 0.8f, 0.4f, 0.2f, 0.1f}) {
    const core::Scene s = volume_scene(cell, v);
    const Rendered r = render_both(s);
    const std::vector<float> truth = closed_form(s, r.plan, r.modern.aovs.at(core::AovId::kDepth));
    const Errors el = error_of(r.legacy.aovs.at(core::AovId::kVolume), truth);
    const Errors em = error_of(r.modern.aovs.at(core::AovId::kVolume), truth);
    const core::ConsistencyReport c = core::compare_backends(r.modern, r.legacy);
    std::printf(
        "[tessellation %.1f m, %zu triangles] legacy volume error mean %.4f max %.3f (modern "
        "%.5f); "
        "ambient PSNR legacy vs modern %.1f dB (front)\n",
        cell, s.triangle_count(), el.mean, el.max, em.mean, c.ambient_front.psnr_db);
    if (cell == 0.2f) at_02 = el.mean;
    if (cell == 1.6f) at_16 = el.mean;
  }
  EXPECT_LE(at_02, 0.03);
  EXPECT_GT(at_16, 2 * at_02);  // the error is the tessellation's, and it shows
}

}  // namespace
