// Line-integral SSAO against closed forms (the analytic tests of docs/ssao.md): a plane reads 0.5 at any
// tilt, a concave edge follows the dense reference, a floating ball leaves no halo, and the
// cross-bilateral filter keeps depth steps while cutting the noise.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/reference/ao_cosine_truth.hpp"
#include "core/reference/ao_truth.hpp"
#include "core/reference/ssao_error.hpp"
#include "core/base/mesh_builder.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 256, kH = 192;
constexpr float kR = 0.5f;                      // the obscurance sphere's radius
constexpr float kConnect = 2.0f;                // core::SsaoPlan::connect under test
constexpr double kHorizonEdgeTolerance = 0.05;  // horizon ao against ao_cosine_truth, per bin

core::Scene empty_scene() {
  core::Scene s = default_scene();
  s.meshes.clear();
  s.objects.clear();
  s.volumes.clear();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  s.camera.position = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 50.0f;
  s.camera.near = 0.1f;
  s.camera.far = 50.0f;
  s.settings.ssao_radius = kR;
  ++s.geometry_revision;
  return s;
}

void add_box(core::Scene& s, glm::vec3 size, glm::mat4 m) {
  s.meshes.push_back(core::make_box(size));
  s.objects.push_back({"box" + std::to_string(s.objects.size()), int(s.meshes.size() - 1), 0, m});
}

// A plane bounding solid matter, as a depth buffer assumes: a slab `depth` deep (8 m: far beyond
// the sphere's reach, so the back-face layer does not read it as thin) whose front face is the
// z = 0 plane of `m`, `size` wide.
void add_plane(core::Scene& s, glm::vec2 size, glm::mat4 m, float depth = 8.0f) {
  add_box(s, {size.x, size.y, depth}, m * glm::translate(glm::mat4(1), {0, 0, -depth / 2}));
}

// `connect` < 0: the plan's default for core::SsaoPlan::connect; else that value.
core::Frame render_ao(const core::Scene& s, bool reference = false,
                      core::SsaoMethod method = core::SsaoMethod::kVolumetric,
                      float connect = -1.0f) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.ssao = method;
  ps.ssao_reference = reference;
  std::vector<std::string> aovs = {"ao_raw", "ao", "depth"};
  if (reference) aovs.push_back("ao_reference");
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  core::FramePlan plan = core::plan_frame(s, s.camera, ps);
  if (connect >= 0) plan.ssao.connect = connect;
  return render_or_fail(session, plan, aovs);
}

// View-space position of a pixel centre from the linear depth AOV.
glm::vec3 view_position(const core::FramePlan& plan, const core::Aov& depth, int x, int y) {
  const glm::vec4 v =
      plan.inverse_projection * glm::vec4((x + 0.5f) / kW * 2 - 1, 1 - (y + 0.5f) / kH * 2, 1, 1);
  const glm::vec3 dir = glm::vec3(v) / v.w;
  return dir * (depth.data[y * kW + x] / -dir.z);
}

TEST(Ssao, a_plane_reads_one_half_at_tilts_up_to_60_degrees) {
  for (float tilt : {0.0f, 15.0f, 30.0f, 45.0f, 60.0f, 75.0f}) {
    core::Scene s = empty_scene();
    // A 40 m plane through (0, 0, -6), its normal turned `tilt` degrees away from the camera.
    add_plane(s, {40, 40},
              glm::rotate(glm::translate(glm::mat4(1), {0, 0, -6.0f}), glm::radians(tilt),
                          glm::vec3(1, 0, 0)));
    const core::Frame f = render_ao(s);
    std::vector<float> dev;
    double sum = 0;
    for (int y = 8; y < kH - 8; ++y) {  // the interior: away from the frame's edge
      for (int x = 8; x < kW - 8; ++x) {
        if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] <= 0) continue;
        const float a = f.aovs.at(core::AovId::kAoRaw).data[y * kW + x];
        sum += a;
        dev.push_back(std::abs(a - 0.5f));
      }
    }
    ASSERT_GT(dev.size(), 10000u);
    std::sort(dev.begin(), dev.end());
    const double mean = sum / dev.size(), p99 = dev[dev.size() * 99 / 100];
    std::printf(
        "plane tilted %2.0f deg: ao_raw mean %.4f, 99th-percentile |ao - 0.5| %.4f (%zu px)\n",
        tilt, mean, p99, dev.size());
    if (tilt <= 60.0f) {
      EXPECT_NEAR(mean, 0.5, 0.01) << tilt;
      EXPECT_LE(p99, 0.03) << tilt;
    }
  }
}

TEST(Ssao, a_floating_ball_leaves_no_halo_on_the_wall_behind_it) {
  core::Scene s = empty_scene();
  add_plane(s, {40, 40}, glm::translate(glm::mat4(1), {0, 0, -6.0f}));  // the wall at 6 m
  s.meshes.push_back(core::make_uv_sphere(0.6f, 32, 20));                    // 2.4 m in front of it
  s.objects.push_back(
      {"ball", int(s.meshes.size() - 1), 0, glm::translate(glm::mat4(1), {0, 0, -3.0f})});
  ++s.geometry_revision;
  // The plain pair rule (connect 0) and the continuity test (core::SsaoPlan::connect): both.
  for (float connect : {0.0f, kConnect}) {
    const core::Frame f = render_ao(s, false, core::SsaoMethod::kVolumetric, connect);
    double worst = 0;
    int n = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const float z = f.aovs.at(core::AovId::kDepth).data[y * kW + x];
        if (z < 5.9f) continue;  // the ball itself
        // Wall pixels within 40 px of the ball's outline (it is ~40 px in radius at the centre).
        const float r = std::hypot(x + 0.5f - kW / 2.0f, y + 0.5f - kH / 2.0f);
        if (r > 95.0f) continue;
        worst = std::max(worst, double(std::abs(f.aovs.at(core::AovId::kAoRaw).data[y * kW + x] - 0.5f)));
        ++n;
      }
    }
    std::printf("wall around a floating ball (connect %.1f): max |ao_raw - 0.5| %.4f over %d px\n",
                connect, worst, n);
    ASSERT_GT(n, 5000);
    EXPECT_LE(worst, 0.02) << connect;
  }
}

TEST(Ssao, concave_edge_follows_the_dense_reference_and_the_filter_cuts_its_noise_4x) {
  core::Scene s = empty_scene();
  // A floor (y = -1.2) meeting a wall (z = -5) along a line across the view, both 2 m thick so
  // that the ray-cast truth sees solid matter behind them (a depth buffer assumes it).
  add_box(s, {40, 2, 40}, glm::translate(glm::mat4(1), {0, -2.2f, -5.0f}));
  add_box(s, {40, 40, 2}, glm::translate(glm::mat4(1), {0, 0, -6.0f}));
  s.camera.position = {0, 0.8f, 0};
  s.camera.target = {0, -0.6f, -5};
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  const core::FramePlan plan = core::plan_frame(s, s.camera, ps);
  const glm::mat4 to_world = glm::inverse(plan.view);
  // Three rules: the talk's plain pair rule (vo_plain), the same with the continuity test, and the
  // default vo, whose back-face layer bounds each line's occupied interval.
  const std::array<const char*, 3> kRule = {"vo_plain", "vo_plain + connect", "vo (back faces, strata)"};
  std::vector<double> gap(3);    // |ao - exact| in the bin nearest the edge
  std::vector<double> gap_v(3);  // the largest |mean v - v(exact)| over the bins with t < 0.3 R
  for (int pass = 0; pass < 3; ++pass) {
    const float connect = pass == 1 ? kConnect : 0.0f;
    const core::SsaoMethod method =
        pass == 2 ? core::SsaoMethod::kVolumetric : core::SsaoMethod::kVolumetricPlain;
    const core::Frame f = render_ao(s, true, method, connect);
    const core::Aov truth = core::ao_truth(s, plan, f.aovs.at(core::AovId::kDepth), kR, 256);
    constexpr int kBins = 10;
    std::vector<double> ao(kBins), ref(kBins), tru(kBins), vis(kBins);
    std::vector<int> count(kBins);
    double noise_raw = 0, noise_filtered = 0;  // squared deviation from the dense reference, t < R
    int noise_n = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 8; x < kW - 8; ++x) {
        if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] <= 0) continue;
        const glm::vec3 p =
            glm::vec3(to_world * glm::vec4(view_position(plan, f.aovs.at(core::AovId::kDepth), x, y), 1));
        const float t =
            std::max(std::abs(p.y + 1.2f), std::abs(p.z + 5.0f));  // distance from the edge
        const int b = int(t / (1.2f * kR) * kBins);
        if (b >= kBins) continue;
        const float a = f.aovs.at(core::AovId::kAo).data[y * kW + x],
                    r = f.aovs.at(core::AovId::kAoReference).data[y * kW + x];
        ao[b] += a;
        vis[b] += std::clamp(2.0 * (1.0 - a), 0.0, 1.0);  // the visibility the colour uses
        ref[b] += r;
        tru[b] += truth.data[y * kW + x];
        ++count[b];
        if (t < kR) {
          noise_raw += std::pow(f.aovs.at(core::AovId::kAoRaw).data[y * kW + x] - r, 2);
          noise_filtered += std::pow(a - r, 2);
          ++noise_n;
        }
      }
    }
    std::printf("%s:\n  t/R    ao     ao_reference  ao_truth  exact volumetric   v      v exact   pixels\n",
                kRule[pass]);
    for (int b = 0; b < kBins; ++b) {
      if (count[b] < 20) continue;
      const double t = (b + 0.5) * 1.2 * kR / kBins;
      const double exact =
          t < kR ? 0.5 + 0.5 * std::pow(kR - t, 2) * (2 * kR + t) / (4 * std::pow(kR, 3)) : 0.5;
      const double v_exact = std::clamp(2.0 * (1.0 - exact), 0.0, 1.0);
      std::printf("  %.2f  %.4f  %.4f        %.4f    %.4f          %.4f %.4f    %d\n", t / kR,
                  ao[b] / count[b], ref[b] / count[b], tru[b] / count[b], exact, vis[b] / count[b],
                  v_exact, count[b]);
      if (t < 0.3 * kR) gap_v[pass] = std::max(gap_v[pass], std::abs(vis[b] / count[b] - v_exact));
      // The back-face interval steps from the floor's share to 1 where a sample crosses onto the
      // wall; vo's stratified samples (core/ssao/ssao_strata.hpp) differ from pixel to pixel, so
      // the filter integrates that step finely (a fixed pattern's 6 samples left 0.034 here).
      EXPECT_NEAR(ao[b] / count[b], ref[b] / count[b], 0.03) << "bin " << b;
      // The ray-cast truth is the closed form (up to the bin's width and 256 samples a pixel).
      EXPECT_NEAR(tru[b] / count[b], exact, 0.02) << "bin " << b;
      if (b == 0) gap[pass] = std::abs(ao[b] / count[b] - exact);
    }
    // The 6 rotated samples' noise around the dense limit, before and after the 5x5 filter.
    const double rms_raw = std::sqrt(noise_raw / noise_n),
                 rms_filtered = std::sqrt(noise_filtered / noise_n);
    std::printf(
        "near the edge: RMS(ao_raw - ao_reference) %.4f, RMS(ao - ao_reference) %.4f: variance cut "
        "%.1fx\n",
        rms_raw, rms_filtered, std::pow(rms_raw / rms_filtered, 2));
    // With connect the 6 samples also carry a bias against the dense grid (the connect weight is
    // not linear in the sample's radius), which no filter removes, so its printed cut is lower
    // and not held to 4x. The talk's rule and vo, whose samples' error is noise, keep 4x.
    if (pass != 1) {
      EXPECT_GE(std::pow(rms_raw / rms_filtered, 2), 4.0) << kRule[pass];
    }
  }
  std::printf("concave price at t/R = 0.06: |ao - exact| %.4f plain, %.4f with connect %.1f, "
              "%.4f with back faces\n",
              gap[0], gap[1], kConnect, gap[2]);
  std::printf("largest |v - v exact| for t < 0.3 R: %.4f plain, %.4f with connect, %.4f with back "
              "faces\n",
              gap_v[0], gap_v[1], gap_v[2]);
  EXPECT_LT(gap[1], gap[0] - 0.05);  // the continuity test narrows it, by a clear margin
  // Where the picture shows it, vo leaves at most 0.08 of visibility (the plain rule: 0.37).
  EXPECT_LE(gap_v[2], 0.08);
  EXPECT_LT(gap_v[2], gap_v[1]);
}

// RMSE of v against v(ao_truth) over the covered pixels whose world point `keep` accepts, after
// rendering `plan` (a vo plan with one switch changed by the caller); `pixels` gets their count.
template <typename Keep>
double rmse_v_where(const core::Scene& s, const core::FramePlan& plan, Keep keep, int* pixels) {
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  const core::Frame f = render_or_fail(session, plan, {"ao", "depth"});
  const core::Aov& depth = f.aovs.at(core::AovId::kDepth);
  const core::Aov v = core::ao_visibility(f.aovs.at(core::AovId::kAo));
  const core::Aov v_truth = core::ao_visibility(core::ao_truth(s, plan, depth, kR, 256));
  const glm::mat4 to_world = glm::inverse(plan.view);
  double sq = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (depth.data[y * kW + x] <= 0) continue;
      const glm::vec3 p = glm::vec3(to_world * glm::vec4(view_position(plan, depth, x, y), 1));
      if (!keep(p)) continue;
      sq += std::pow(double(v.data[y * kW + x]) - double(v_truth.data[y * kW + x]), 2);
      ++n;
    }
  }
  *pixels = n;
  return n > 0 ? std::sqrt(sq / n) : 0.0;
}

core::FramePlan vo_plan(const core::Scene& s) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.ssao = core::SsaoMethod::kVolumetric;
  return core::plan_frame(s, s.camera, ps);
}

// RMSE of v over the pixels `keep` accepts (more than `min_pixels` of them), without and with vo's
// second front layer (core::SsaoPlan::second_front, vo's default); printed under `what`.
template <typename Keep>
std::array<double, 2> without_and_with_second_front(const core::Scene& s, Keep keep, int min_pixels,
                                                    const char* what) {
  std::array<double, 2> rmse_v{};
  for (int second = 0; second < 2; ++second) {
    core::FramePlan plan = vo_plan(s);
    EXPECT_TRUE(plan.ssao.second_front);
    plan.ssao.second_front = second == 1;
    int n = 0;
    rmse_v[second] = rmse_v_where(s, plan, keep, &n);
    EXPECT_GT(n, min_pixels);
  }
  std::printf("%s: RMSE v against the truth %.4f without the second front layer, %.4f with it\n",
              what, rmse_v[0], rmse_v[1]);
  return rmse_v;
}

// A ball resting on the floor: the floor beside it, seen past the ball's front, goes on behind the
// ball. With the back faces alone, a line through the ball reads empty behind it, and the floor
// brighter than the ray-cast truth; the second front layer (core::SsaoPlan::second_front) sees the
// floor there.
TEST(Ssao, a_ball_resting_on_the_floor_darkens_it_nearer_the_truth_with_the_second_front_layer) {
  core::Scene s = empty_scene();
  add_box(s, {40, 2, 40}, glm::translate(glm::mat4(1), {0, -2.0f, -5.0f}));  // floor top y = -1
  constexpr float kBall = 0.4f;
  s.meshes.push_back(core::make_uv_sphere(kBall, 48, 32));
  s.objects.push_back({"ball", int(s.meshes.size() - 1), 0,
                       glm::translate(glm::mat4(1), {0, -1.0f + kBall, -5.0f})});
  s.camera.position = {0, 0.6f, 0};
  s.camera.target = {0, -0.8f, -5};
  ++s.geometry_revision;
  // The floor within the sphere's reach of the ball.
  const auto floor_near_ball = [&](const glm::vec3& p) {
    return p.y <= -0.99f && std::hypot(p.x, p.z + 5.0f) <= kBall + kR;
  };
  const auto rmse_v =
      without_and_with_second_front(s, floor_near_ball, 1000, "floor beside a resting ball");
  EXPECT_LT(rmse_v[1], 0.8 * rmse_v[0]);
}

// A wall standing on the floor, its underside on the floor's top: seen from above, a line through
// the wall's foot meets the underside, a back face, though the floor goes on below it. Without the
// second front layer (core::SsaoPlan::second_front: the floor's top face begins there) that
// line reads the wall as ending there, and the foot brighter than the ray-cast truth.
TEST(Ssao, a_wall_standing_on_the_floor_reads_nearer_the_truth_with_the_second_front_layer) {
  core::Scene s = empty_scene();
  add_box(s, {40, 2, 40}, glm::translate(glm::mat4(1), {0, -2.0f, -5.0f}));  // floor top y = -1
  add_box(s, {40, 2, 0.6f}, glm::translate(glm::mat4(1), {0, 0.0f, -5.3f}));  // on it, face z = -5
  s.camera.position = {0, 1.2f, 0};
  s.camera.target = {0, -0.8f, -5};
  ++s.geometry_revision;
  // The wall and the floor within the sphere's reach of the foot.
  const auto near_foot = [](const glm::vec3& p) {
    return std::max(p.y + 1.0f, std::abs(p.z + 5.0f)) <= kR;
  };
  const auto rmse_v = without_and_with_second_front(s, near_foot, 2000, "a wall's foot");
  EXPECT_LT(rmse_v[1], 0.8 * rmse_v[0]);
}

// A wall under an eave, seen from above: a line through the eave meets its underside, a back
// face, and then the wall behind it, hidden. With the back faces alone that line reads empty past
// the eave, and the wall below it brighter than the ray-cast truth; the second front layer
// (core::SsaoPlan::second_front) knows where the wall begins.
TEST(Ssao, a_wall_under_an_eave_reads_nearer_the_truth_with_the_second_front_layer) {
  core::Scene s = empty_scene();
  add_box(s, {40, 2, 40}, glm::translate(glm::mat4(1), {0, -2.0f, -5.0f}));   // floor top y = -1
  add_box(s, {40, 4, 0.6f}, glm::translate(glm::mat4(1), {0, 1.0f, -5.3f}));  // face z = -5
  constexpr float kEave = 0.45f;                                               // its underside
  // 5 cm thick, 30 cm deep: a line through it reaches the sphere of a point below, and the wall
  // behind its underside begins within that sphere.
  add_box(s, {40, 0.05f, 0.3f}, glm::translate(glm::mat4(1), {0, kEave + 0.025f, -4.85f}));
  s.camera.position = {0, 3.0f, 0};
  s.camera.target = {0, -0.3f, -5};
  ++s.geometry_revision;
  // The wall's face within the sphere's reach below the eave.
  const auto under_eave = [](const glm::vec3& p) {
    return std::abs(p.z + 5.0f) < 0.01f && p.y < kEave && p.y > kEave - kR;
  };
  const auto rmse_v = without_and_with_second_front(s, under_eave, 1000, "a wall under an eave");
  EXPECT_LT(rmse_v[1], 0.85 * rmse_v[0]);
}

TEST(Ssao, the_filter_keeps_a_depth_step_sharp) {
  // A depth step: a near plane on the left half of the view, a far one behind it everywhere.
  core::Scene s = empty_scene();
  add_plane(s, {40, 40},
            glm::rotate(glm::translate(glm::mat4(1), {0, 0, -8.0f}), glm::radians(70.0f),
                        glm::vec3(1, 0, 0)));
  add_plane(s, {20, 40}, glm::translate(glm::mat4(1), {-10.0f, 0, -3.0f}), 2.0f);  // ends at 5 m
  // The filter is every method's; the talk's rule reads the far side beside the step as a plane,
  // so what moves there is the filter's doing alone.
  const core::SsaoMethod method = core::SsaoMethod::kVolumetricPlain;
  const core::Frame f = render_ao(s, false, method);
  // Beside the step, on the far side, the filter must not pull the near side's AO across.
  double worst_step = 0;
  for (int y = 16; y < kH - 16; ++y) {
    for (int x = kW / 2 + 1; x < kW / 2 + 4; ++x) {
      if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] < 6.0f) continue;  // only far-side pixels
      const float raw_far = f.aovs.at(core::AovId::kAoRaw).data[y * kW + x + 3];
      worst_step =
          std::max(worst_step, double(std::abs(f.aovs.at(core::AovId::kAo).data[y * kW + x] - raw_far)));
    }
  }
  std::printf("depth step (%s): max move of ao beside it from the far side's ao_raw: %.4f\n",
              std::string(core::ssao_method_name(method)).c_str(), worst_step);
  EXPECT_LT(worst_step, 0.01 + 1e-9);
}

}  // namespace

namespace {

TEST(Ssao, the_points_rival_reads_one_half_on_a_facing_plane_in_the_same_harness) {
  core::Scene s = empty_scene();
  add_plane(s, {40, 40}, glm::translate(glm::mat4(1), {0, 0, -6.0f}));
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.ssao = core::SsaoMethod::kPoints;
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  const core::Frame f =
      render_or_fail(session, core::plan_frame(s, s.camera, ps), {"ao_raw", "ao"});
  double sum = 0, spread = 0;
  for (float a : f.aovs.at(core::AovId::kAoRaw).data) sum += a;
  const double mean = sum / f.aovs.at(core::AovId::kAoRaw).data.size();
  for (float a : f.aovs.at(core::AovId::kAoRaw).data) spread = std::max(spread, std::abs(a - mean));
  std::printf(
      "points rival on a facing plane: ao_raw mean %.4f, max deviation %.4f (16 binary samples)\n",
      mean, spread);
  EXPECT_NEAR(mean, 0.5,
              0.01);  // 8 points and their mirrors: 8 behind any plane through the centre
}

}  // namespace

namespace {

// The horizon rival (GTAO-style, core/ssao/ssao_plan.hpp): on the volumetric scale, ao = 1 - v / 2.

TEST(SsaoHorizon, a_plane_reads_one_half_at_tilts_up_to_60_degrees) {
  for (float tilt : {0.0f, 30.0f, 45.0f, 60.0f, 75.0f}) {
    core::Scene s = empty_scene();
    add_plane(s, {40, 40},
              glm::rotate(glm::translate(glm::mat4(1), {0, 0, -6.0f}), glm::radians(tilt),
                          glm::vec3(1, 0, 0)));
    const core::Frame f = render_ao(s, false, core::SsaoMethod::kHorizon);
    std::vector<float> dev_raw, dev;
    double sum_raw = 0, sum = 0;
    for (int y = 8; y < kH - 8; ++y) {
      for (int x = 8; x < kW - 8; ++x) {
        if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] <= 0) continue;
        const float r = f.aovs.at(core::AovId::kAoRaw).data[y * kW + x], a = f.aovs.at(core::AovId::kAo).data[y * kW + x];
        sum_raw += r;
        sum += a;
        dev_raw.push_back(std::abs(r - 0.5f));
        dev.push_back(std::abs(a - 0.5f));
      }
    }
    ASSERT_GT(dev.size(), 10000u);
    std::sort(dev_raw.begin(), dev_raw.end());
    std::sort(dev.begin(), dev.end());
    const double mean_raw = sum_raw / dev.size(), mean = sum / dev.size(),
                 p99_raw = dev_raw[dev.size() * 99 / 100], p99 = dev[dev.size() * 99 / 100];
    std::printf(
        "horizon, plane tilted %2.0f deg: ao_raw mean %.4f (99th pct |ao_raw - 0.5| %.4f), ao mean "
        "%.4f (99th pct %.4f)\n",
        tilt, mean_raw, p99_raw, mean, p99);
    if (tilt <= 60.0f) {
      // Two slices a pixel read a tilted plane's cosine integral a little high or low by slice
      // angle (their mean over the tile is exact); the filter averages the tile's angles.
      EXPECT_NEAR(mean_raw, 0.5, 0.01) << tilt;
      EXPECT_NEAR(mean, 0.5, 0.01) << tilt;
      EXPECT_LE(p99, 0.03) << tilt;
    }
  }
}

TEST(SsaoHorizon, a_floating_ball_leaves_no_halo_on_the_wall_behind_it) {
  core::Scene s = empty_scene();
  add_box(s, {40, 40, 0.1f}, glm::translate(glm::mat4(1), {0, 0, -6.05f}));
  s.meshes.push_back(core::make_uv_sphere(0.6f, 32, 20));
  s.objects.push_back(
      {"ball", int(s.meshes.size() - 1), 0, glm::translate(glm::mat4(1), {0, 0, -3.0f})});
  ++s.geometry_revision;
  const core::Frame f = render_ao(s, false, core::SsaoMethod::kHorizon);
  double worst = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] < 5.9f) continue;
      if (std::hypot(x + 0.5f - kW / 2.0f, y + 0.5f - kH / 2.0f) > 95.0f) continue;
      worst = std::max(worst, double(std::abs(f.aovs.at(core::AovId::kAoRaw).data[y * kW + x] - 0.5f)));
      ++n;
    }
  }
  std::printf("horizon, wall around a floating ball: max |ao_raw - 0.5| %.4f over %d px\n", worst,
              n);
  ASSERT_GT(n, 5000);
  EXPECT_LE(worst, 0.02);  // the horizon only counts what lies within R of the pixel
}

TEST(SsaoHorizon, a_concave_edge_reads_darker_than_the_plane_near_its_cosine_reference) {
  core::Scene s = empty_scene();
  add_box(s, {40, 2, 40}, glm::translate(glm::mat4(1), {0, -2.2f, -5.0f}));
  add_box(s, {40, 40, 2}, glm::translate(glm::mat4(1), {0, 0, -6.0f}));
  s.camera.position = {0, 0.8f, 0};
  s.camera.target = {0, -0.6f, -5};
  const core::Frame f = render_ao(s, false, core::SsaoMethod::kHorizon);
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  const core::FramePlan plan = core::plan_frame(s, s.camera, ps);
  const glm::mat4 to_world = glm::inverse(plan.view);
  const core::Aov cosine = core::ao_cosine_truth(s, plan, f.aovs.at(core::AovId::kDepth), kR, 256);
  constexpr int kBins = 10;
  std::vector<double> ao(kBins), raw(kBins), ref(kBins);
  std::vector<int> count(kBins);
  for (int y = 0; y < kH; ++y) {
    for (int x = 8; x < kW - 8; ++x) {
      if (f.aovs.at(core::AovId::kDepth).data[y * kW + x] <= 0) continue;
      const glm::vec3 p =
          glm::vec3(to_world * glm::vec4(view_position(plan, f.aovs.at(core::AovId::kDepth), x, y), 1));
      const float t = std::max(std::abs(p.y + 1.2f), std::abs(p.z + 5.0f));
      const int b = int(t / (1.2f * kR) * kBins);
      if (b >= kBins) continue;
      ao[b] += f.aovs.at(core::AovId::kAo).data[y * kW + x];
      raw[b] += f.aovs.at(core::AovId::kAoRaw).data[y * kW + x];
      ref[b] += cosine.data[y * kW + x];
      ++count[b];
    }
  }
  std::printf("  t/R    horizon ao_raw  ao      ao_cosine_truth   pixels\n");
  for (int b = 0; b < kBins; ++b) {
    if (count[b] < 20) continue;
    const double t = (b + 0.5) * 1.2 * kR / kBins;
    std::printf("  %.2f   %.4f          %.4f  %.4f            %d\n", t / kR, raw[b] / count[b],
                ao[b] / count[b], ref[b] / count[b], count[b]);
    EXPECT_NEAR(ao[b] / count[b], ref[b] / count[b], kHorizonEdgeTolerance) << "bin " << b;
  }
  // Darker than the plane (0.5) near the edge, by a margin no noise gives.
  ASSERT_GE(count[0], 20);
  EXPECT_GT(ao[0] / count[0], 0.6);
  EXPECT_GT(ao[0] / count[0], ao[kBins / 2] / count[kBins / 2] + 0.05);
}

}  // namespace
