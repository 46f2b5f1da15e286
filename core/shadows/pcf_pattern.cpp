#include "core/shadows/pcf_pattern.hpp"

#include <cmath>
#include <numbers>

namespace twinlight::core {

std::array<float, 4> grid_pcf_weights(float sigma_texels) {
  std::array<float, 4> w{};
  float sum = 0.0f;
  for (int i = 0; i < 4; ++i) {
    const float x = (float(i) - 1.5f) / sigma_texels;
    w[i] = std::exp(-0.5f * x * x);
    sum += w[i];
  }
  for (float& v : w) v /= sum;
  return w;
}

std::array<glm::vec2, kRotatedPcfTaps> rotated_pcf_taps(float sigma_texels) {
  // The grid's variance per axis: its weighted tap offsets, plus the 2x2 compare's tent (1/6).
  // Each rotated tap is a 2x2 compare too, so its points carry the rest of the variance.
  const std::array<float, 4> w = grid_pcf_weights(sigma_texels);
  float grid = 0.0f;
  for (int i = 0; i < 4; ++i) grid += w[i] * (float(i) - 1.5f) * (float(i) - 1.5f);
  const float sigma = std::sqrt(grid);
  const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
  std::array<glm::vec2, kRotatedPcfTaps> taps{};
  for (int i = 0; i < kRotatedPcfTaps; ++i) {
    // The radius at the Gaussian's (i + 0.5) / n quantile: a 2D Gaussian's radius is Rayleigh.
    const float u = (float(i) + 0.5f) / float(kRotatedPcfTaps);
    const float r = sigma * std::sqrt(-2.0f * std::log(1.0f - u));
    const float a = golden * float(i);
    taps[i] = r * glm::vec2(std::cos(a), std::sin(a));
  }
  return taps;
}

std::array<float, kPcfTileSize * kPcfTileSize> pcf_rotation_tile() {
  // Sixteenths of a turn, arranged (by a search) so that every horizontal and vertical neighbour,
  // across the tile's wrap too, is at least 4 sixteenths away: a Bayer matrix, which spreads
  // values in [0, 16) and not on a circle, has 15 above 0 across its wrap.
  constexpr int kOrder[16] = {12, 3, 10, 2, 0, 7, 14, 6, 8, 15, 5, 13, 4, 11, 1, 9};
  std::array<float, kPcfTileSize * kPcfTileSize> tile{};
  for (int i = 0; i < 16; ++i) tile[i] = 2.0f * std::numbers::pi_v<float> * float(kOrder[i]) / 16.0f;
  return tile;
}

}  // namespace twinlight::core
