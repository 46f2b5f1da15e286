// vo's stratified samples (core/ssao/ssao_strata.hpp) against their definition: rings of equal
// chord-weighted volume, one pair a ring a pixel, the tile's (angle, offset) stratified in both at
// once, and, the point of it, a quadrature over the tile of a concave edge's step that is far
// closer to the dense integral than the fixed pattern's over the same 16 turns.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "core/ssao/ssao_pattern.hpp"
#include "core/ssao/ssao_strata.hpp"

namespace twinlight::core {
namespace {

constexpr int kPairs = 3;
const double kPi = std::numbers::pi;

// The chord-weighted share of the unit disk where `inside` holds, by a 1024^2 raster.
template <class F>
double dense_share(F inside) {
  constexpr int n = 1024;
  double in = 0, all = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * 2.0 / n - 1.0, y = (j + 0.5) * 2.0 / n - 1.0;
      const double q = 1.0 - x * x - y * y;
      if (q <= 0) continue;
      all += std::sqrt(q);
      if (inside(glm::vec2(float(x), float(y)))) in += std::sqrt(q);
    }
  }
  return in / all;
}

TEST(SsaoStrata, the_volume_share_is_the_chord_weighted_area_and_its_inverse_inverts_it) {
  EXPECT_DOUBLE_EQ(ssao_volume_within(0.0), 0.0);
  EXPECT_DOUBLE_EQ(ssao_volume_within(1.0), 1.0);
  for (double r : {0.2, 0.487, 0.7, 0.95}) {
    EXPECT_NEAR(ssao_volume_within(r), dense_share([r](glm::vec2 p) { return glm::length(p) < r; }),
                2e-3)
        << "r " << r;
    EXPECT_NEAR(ssao_radius_of_volume(ssao_volume_within(r)), r, 1e-12);
  }
}

TEST(SsaoStrata, each_pixel_has_one_pair_in_each_ring_and_the_tile_fills_every_ring_evenly) {
  const std::vector<float> tile = ssao_rotation_tile(4);
  const std::vector<glm::vec2> p = ssao_stratified_points(tile, kPairs);
  ASSERT_EQ(p.size(), tile.size() * kPairs);
  const int n = int(tile.size());
  for (int i = 0; i < kPairs; ++i) {
    std::set<int> offset_bins;  // the ring's volume offset, in sixteenths
    for (int k = 0; k < n; ++k) {
      const double f = ssao_volume_within(glm::length(p[k * kPairs + i])) * kPairs - i;
      ASSERT_GT(f, 0.0) << "entry " << k << " ring " << i;
      ASSERT_LT(f, 1.0) << "entry " << k << " ring " << i;
      offset_bins.insert(int(f * n));
      // Ring i is turned i pi / pairs from the tile's angle.
      const double a = std::atan2(p[k * kPairs + i].y, p[k * kPairs + i].x);
      const double turn = std::remainder(a - tile[k] - i * kPi / kPairs, kPi);
      EXPECT_NEAR(turn, 0.0, 1e-5) << "entry " << k << " ring " << i;
    }
    EXPECT_EQ(offset_bins.size(), size_t(n)) << "ring " << i << ": one offset a sixteenth";
  }
  // Angle and offset stratified at once: one entry in each quarter of angle x quarter of offset.
  std::set<int> cells;
  for (int k = 0; k < n; ++k) {
    const double f = ssao_volume_within(glm::length(p[k * kPairs])) * kPairs;
    const int level = int(std::lround(tile[k] / (kPi / n))) % n;  // the angle's place, jitter aside
    cells.insert(level / 4 * 4 + int(f * 4));
  }
  EXPECT_EQ(cells.size(), 16u);
  EXPECT_TRUE(ssao_stratified_points(tile, 0).empty());
  EXPECT_TRUE(ssao_stratified_points({0.1f, 0.2f, 0.3f}, kPairs).empty());
}

// A line at disk offset p crosses onto a wall where p.x > c (the concave edge seen from the floor:
// the wall's lines are solid, the floor's are not). The tile's average of each pixel's estimate
// against the dense share, over walls at every distance and direction.
TEST(SsaoStrata, over_the_tile_a_concave_step_integrates_far_closer_than_the_fixed_pattern) {
  const std::vector<float> tile = ssao_rotation_tile(4);
  const std::vector<glm::vec2> strata = ssao_stratified_points(tile, kPairs);
  const SsaoPattern& fixed = default_ssao_pattern();
  double worst_strata = 0, worst_fixed = 0;
  for (double c = -0.9; c < 0.95; c += 0.1) {
    for (double wall_angle : {0.0, 0.3, 0.7, 1.2}) {
      const glm::vec2 n(float(std::cos(wall_angle)), float(std::sin(wall_angle)));
      auto solid = [&](glm::vec2 p) { return glm::dot(p, n) > c; };
      const double exact = dense_share(solid);
      double s = 0, f = 0;
      for (size_t k = 0; k < tile.size(); ++k) {
        for (int i = 0; i < kPairs; ++i) {
          const glm::vec2 q = strata[k * kPairs + i];
          s += (solid(q) + solid(-q)) / (2.0 * kPairs);
        }
        const float a = tile[k];
        const glm::mat2 rot(std::cos(a), std::sin(a), -std::sin(a), std::cos(a));
        for (size_t j = 0; j < fixed.points.size(); ++j)
          f += fixed.volume[j] * solid(rot * fixed.points[j]);
      }
      worst_strata = std::max(worst_strata, std::abs(s / tile.size() - exact));
      worst_fixed = std::max(worst_fixed, std::abs(f / tile.size() - exact));
    }
  }
  std::printf("largest |tile mean - dense share| of a step: stratified %.4f, fixed pattern %.4f\n",
              worst_strata, worst_fixed);
  EXPECT_LT(worst_strata, 0.04);
  EXPECT_LT(worst_strata, 0.5 * worst_fixed);
}

}  // namespace
}  // namespace twinlight::core
