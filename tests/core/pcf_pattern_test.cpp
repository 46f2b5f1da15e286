// The shadow mask's rotated PCF pattern against the grid it replaces: the same blur of an edge,
// every rotation of the tile distinct, neighbours far apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "core/shadows/pcf_pattern.hpp"

namespace twinlight::core {
namespace {

TEST(PcfPattern, grid_weights_are_a_normalised_symmetric_gaussian) {
  const auto w = grid_pcf_weights(0.75f);
  EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(w[0], w[3]);
  EXPECT_FLOAT_EQ(w[1], w[2]);
  // exp(-0.5 (1.5 / 0.75)^2) / exp(-0.5 (0.5 / 0.75)^2) = exp(-2 + 2 / 9)
  EXPECT_NEAR(w[0] / w[1], std::exp(-2.0f + 2.0f / 9.0f), 1e-5f);
}

TEST(PcfPattern, rotated_taps_spread_as_far_as_the_grid_in_every_direction) {
  const float sigma = 0.75f;
  const auto w = grid_pcf_weights(sigma);
  double grid = 0.0;  // variance along one axis of the grid's taps (both filters add the 2x2 tent)
  for (int i = 0; i < 4; ++i) grid += w[i] * (i - 1.5) * (i - 1.5);
  const auto taps = rotated_pcf_taps(sigma);
  // Averaged over the tile's rotations the pattern is isotropic: its mean squared radius over two
  // is the variance along any axis. The quantile radii give a 2D Gaussian's second moment to
  // within the 4-point quadrature's error, 10 %.
  double r2 = 0.0;
  for (const glm::vec2& t : taps) r2 += double(glm::dot(t, t)) / taps.size();
  EXPECT_NEAR(r2 / 2.0, grid, 0.10 * grid);
  // Radii grow, no tap at the centre, none outside the grid's own +-1.5 texel square's circle.
  for (int i = 1; i < kRotatedPcfTaps; ++i)
    EXPECT_GT(glm::length(taps[i]), glm::length(taps[i - 1]));
  EXPECT_GT(glm::length(taps[0]), 0.2f);
  EXPECT_LT(glm::length(taps[kRotatedPcfTaps - 1]), 1.5f * std::sqrt(2.0f));
}

TEST(PcfPattern, the_tile_holds_sixteen_distinct_rotations_and_neighbours_differ) {
  const auto tile = pcf_rotation_tile();
  std::set<float> distinct(tile.begin(), tile.end());
  EXPECT_EQ(distinct.size(), 16u);
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  for (float a : tile) {
    EXPECT_GE(a, 0.0f);
    EXPECT_LT(a, two_pi);
  }
  // Horizontal and vertical neighbours (wrapping, as the tile repeats) are at least a quarter
  // turn apart: the bilateral's 5 taps along a row or a column see varied rotations.
  auto gap = [&](float a, float b) {
    const float d = std::fabs(a - b);
    return std::min(d, two_pi - d);
  };
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const float a = tile[y * 4 + x];
      EXPECT_GE(gap(a, tile[y * 4 + (x + 1) % 4]), 4.0f * two_pi / 16.0f - 1e-5f);
      EXPECT_GE(gap(a, tile[((y + 1) % 4) * 4 + x]), 4.0f * two_pi / 16.0f - 1e-5f);
    }
  }
}

}  // namespace
}  // namespace twinlight::core
