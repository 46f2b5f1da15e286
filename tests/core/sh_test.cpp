// SH rig math against its ground truth: exact sums of clamped cosines and exact projections.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/sh/rig.hpp"
#include "core/sh/sh.hpp"

namespace twinlight::core {
namespace {

glm::vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> g;
  return glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
}

RigDesc test_rig() {
  RigDesc r;
  r.axes[RigDesc::kPosY] = {0.5f, 0.55f, 0.7f};
  r.axes[RigDesc::kNegY] = {-0.1f, -0.1f, -0.1f};  // a negative light, as the artists used
  r.axes[RigDesc::kPosX] = {0.2f, 0.2f, 0.25f};
  r.axes[RigDesc::kNegZ] = {0.1f, 0.3f, 0.2f};
  r.lights.push_back({glm::normalize(glm::vec3(0.3f, 0.7f, -0.2f)), {1.0f, 0.9f, 0.8f}, 0.4f});
  return r;
}

TEST(Sh, unit_light_head_on_evaluates_to_17_over_16) {
  const glm::vec3 l = glm::normalize(glm::vec3(0.2f, 0.9f, 0.1f));
  const glm::vec3 v = sh_eval(sh_project_directional(l, glm::vec3(1.0f)), l);
  std::printf("head-on value of a unit light: %.6f (exact 1, projection 17/16)\n", v.r);
  EXPECT_NEAR(v.r, 17.0f / 16.0f, 1e-5f);
}

TEST(Sh, single_light_error_is_bounded_by_3_over_32_and_the_bound_is_reached) {
  std::mt19937 rng(1);
  float worst = 0.0f;
  for (int k = 0; k < 200; ++k) {
    const glm::vec3 l = random_unit(rng);
    const Sh9 c = sh_project_directional(l, glm::vec3(1.0f));
    for (int j = 0; j < 200; ++j) {
      const glm::vec3 n = random_unit(rng);
      const float err = std::abs(sh_eval(c, n).r - std::max(0.0f, glm::dot(n, l)));
      EXPECT_LE(err, kClampedCosineMaxError + 1e-5f);
      worst = std::max(worst, err);
    }
  }
  // The bound is tight: at the horizon the error is exactly 3/32.
  const glm::vec3 l(0, 1, 0);
  const float horizon = sh_eval(sh_project_directional(l, glm::vec3(1.0f)), {1, 0, 0}).r;
  std::printf("worst sampled error %.5f, horizon error %.5f, bound %.5f\n", worst, horizon,
              kClampedCosineMaxError);
  EXPECT_NEAR(horizon, kClampedCosineMaxError, 1e-6f);
  EXPECT_GT(worst, 0.08f);
}

TEST(Sh, projection_equals_numerical_projection_of_the_clamped_cosine) {
  // Midpoint quadrature of max(0, n.l) Y_i(n) over the sphere, 1024 x 2048 cells.
  const glm::vec3 l = glm::normalize(glm::vec3(-0.4f, 0.5f, 0.77f));
  const Sh9 c = sh_project_directional(l, glm::vec3(1.0f));
  std::array<double, 9> num{};
  const int nt = 1024, np = 2048;
  for (int i = 0; i < nt; ++i) {
    const double th = std::numbers::pi * (i + 0.5) / nt;
    for (int j = 0; j < np; ++j) {
      const double ph = 2.0 * std::numbers::pi * (j + 0.5) / np;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      const double w = std::sin(th) * (std::numbers::pi / nt) * (2.0 * std::numbers::pi / np);
      const double f = std::max(0.0f, glm::dot(n, l));
      const auto y = sh_basis(n);
      for (int k = 0; k < 9; ++k) num[k] += f * y[k] * w;
    }
  }
  double worst = 0.0;
  for (int k = 0; k < 9; ++k) worst = std::max(worst, std::abs(num[k] - c[k].r));
  std::printf("max |analytic - numerical| over 9 coefficients: %.2e\n", worst);
  EXPECT_LT(worst, 2e-5);
}

TEST(Sh, rig_matches_exact_clamped_cosine_sum_within_stated_bound) {
  const RigDesc rig = test_rig();
  const Sh9 c = rig_to_sh(rig);
  const glm::vec3 bound = rig_truncation_bound(rig);
  std::mt19937 rng(2);
  glm::vec3 worst(0.0f);
  for (int j = 0; j < 20000; ++j) {
    const glm::vec3 n = random_unit(rng);
    const glm::vec3 err = glm::abs(sh_eval(c, n) - rig_exact_ambient(rig, n));
    worst = glm::max(worst, err);
  }
  std::printf("rig max error (%.4f %.4f %.4f), bound (%.4f %.4f %.4f)\n", worst.r, worst.g, worst.b,
              bound.r, bound.g, bound.b);
  EXPECT_LE(worst.r, bound.r);
  EXPECT_LE(worst.g, bound.g);
  EXPECT_LE(worst.b, bound.b);
}

TEST(Sh, negative_down_light_darkens_downward_normals_only_by_its_projection) {
  RigDesc with = test_rig(), without = test_rig();
  without.axes[RigDesc::kNegY] = glm::vec3(0.0f);
  const glm::vec3 down(0, -1, 0), up(0, 1, 0);
  const float d_down = sh_eval(rig_to_sh(with), down).r - sh_eval(rig_to_sh(without), down).r;
  const float d_up = sh_eval(rig_to_sh(with), up).r - sh_eval(rig_to_sh(without), up).r;
  std::printf("negative -y light: change at -y %.4f, at +y %.4f\n", d_down, d_up);
  EXPECT_NEAR(d_down, -0.1f * 17.0f / 16.0f, 1e-5f);
  EXPECT_NEAR(d_up, -0.1f * (1.0f / 4 - 1.0f / 2 + 5.0f / 16), 1e-5f);  // the lobe's tail: -0.00625
}

TEST(Sh, dark_rig_uses_exactly_its_first_four_coefficients) {
  Sh9 c{};
  for (int i = 0; i < 9; ++i) c[i] = glm::vec3(0.1f * (i + 1));
  for (int i = 4; i < 9; ++i) c[i] = glm::vec3(50.0f);  // huge band 2 must not matter
  const Sh4 d = sh_truncate4(c);
  std::mt19937 rng(3);
  for (int j = 0; j < 100; ++j) {
    const glm::vec3 n = random_unit(rng);
    const auto y = sh_basis(n);
    const float expect = 0.1f * y[0] + 0.2f * y[1] + 0.3f * y[2] + 0.4f * y[3];
    EXPECT_NEAR(sh_eval(d, n).r, expect, 1e-6f);
  }
}

TEST(Sh, blend_of_coefficients_is_blend_of_ambient) {
  RigDesc a = test_rig(), b;
  b.axes[RigDesc::kPosZ] = {0.0f, 0.2f, 0.9f};
  b.axes[RigDesc::kNegY] = {-0.3f, 0.0f, 0.1f};
  const Sh9 ca = rig_to_sh(a), cb = rig_to_sh(b);
  std::mt19937 rng(4);
  for (float t : {0.0f, 0.25f, 0.5f, 1.0f}) {
    const glm::vec3 n = random_unit(rng);
    const glm::vec3 lerp = glm::mix(sh_eval(ca, n), sh_eval(cb, n), t);
    const glm::vec3 v = sh_eval(sh_blend(ca, cb, t), n);
    EXPECT_NEAR(glm::length(v - lerp), 0.0f, 1e-6f) << "t=" << t;
  }
}

TEST(Sh, view_space_reprojection_equals_rotating_the_world_result) {
  const RigDesc rig = test_rig();
  const glm::mat3 r(glm::lookAt(glm::vec3(3, 2, 5), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)));
  const Sh9 reprojected = rig_to_sh(rig, r);
  const Sh9 rotated = sh_rotate(rig_to_sh(rig), r);
  float worst = 0.0f;
  for (int i = 0; i < 9; ++i) worst = std::max(worst, glm::length(reprojected[i] - rotated[i]));
  std::printf("max |reprojected - rotated| coefficient difference: %.2e\n", worst);
  EXPECT_LT(worst, 1e-5f);
  std::mt19937 rng(5);
  for (int j = 0; j < 100; ++j) {  // and the function moves with the rotation
    const glm::vec3 n = random_unit(rng);
    EXPECT_NEAR(glm::length(sh_eval(reprojected, r * n) - sh_eval(rig_to_sh(rig), n)), 0.0f, 1e-5f);
  }
}

TEST(Sh, radiance_input_constant_sky_gives_ambient_one) {
  Sh9 radiance{};
  radiance[0] = glm::vec3(2.0f * std::sqrt(std::numbers::pi_v<float>));  // L(w) = 1 everywhere
  const glm::vec3 v = sh_eval(sh_from_radiance(radiance), glm::normalize(glm::vec3(1, -2, 3)));
  EXPECT_NEAR(v.r, 1.0f, 1e-5f);  // E = pi, ambient = E / pi = 1
  // A directional light's radiance SH is I Y(l); given as sh9_radiance its ambient is E / pi,
  // i.e. 1/pi of the same light placed in a rig (a rig light's ambient is E itself).
  const glm::vec3 l = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
  const auto y = sh_basis(l);
  for (int i = 0; i < 9; ++i) radiance[i] = glm::vec3(0.7f * y[i]);
  const Sh9 a = sh_from_radiance(radiance), b = sh_project_directional(l, glm::vec3(0.7f));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a[i].r, b[i].r / std::numbers::pi_v<float>, 1e-6f);
}

TEST(Sh, polynomial_form_evaluates_like_the_basis) {
  const Sh9 c = rig_to_sh(test_rig());
  const Sh9 p = sh_polynomial(c);
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.4f, 0.8f));
  const float x = n.x, y = n.y, z = n.z;
  const glm::vec3 v = p[0] + p[1] * y + p[2] * z + p[3] * x + p[4] * x * y + p[5] * y * z +
                      p[6] * (3 * z * z - 1) + p[7] * x * z + p[8] * (x * x - y * y);
  EXPECT_NEAR(glm::length(v - sh_eval(c, n)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace twinlight::core
