// pcf_pattern.hpp: the shadow mask's filter taps, fixed in core so the shader, the tests and the
// docs read one pattern.
// - kGrid: the 4x4 grid, taps 1 texel apart weighted by a separable Gaussian; its 4 corner taps
//   come first and where they agree the other 12 are skipped.
// - kRotated: the talk's future work, "a noisy PCF pattern": 4 taps drawn from a 2D Gaussian
//   (radii at the Gaussian's quantiles, golden-angle spaced), the whole set rotated per pixel by a
//   4x4 tile of sixteenth turns, neighbours a quarter turn apart or more. Each tap is a hardware 2x2 compare; the 5x5 cross-bilateral
//   filter after the mask averages the rotations of 25 neighbours, so 4 taps a pixel sample the
//   footprint as densely as 100 fixed ones would.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace twinlight::core {

enum class ShadowFilter { kGrid, kRotated };

inline constexpr int kRotatedPcfTaps = 4;
inline constexpr int kPcfTileSize = 4;

// The separable Gaussian weights of the grid's taps at -1.5, -0.5, 0.5, 1.5 texels, normalised.
std::array<float, 4> grid_pcf_weights(float sigma_texels);

// The rotated pattern's offsets in texels, before the per-pixel rotation. `sigma_texels` is the
// grid's Gaussian: the pattern's spread matches the grid's whole footprint (its Gaussian and the
// taps' own bilinear tent), so both filters blur a shadow edge alike.
std::array<glm::vec2, kRotatedPcfTaps> rotated_pcf_taps(float sigma_texels);

// Row-major kPcfTileSize^2 rotation angles in radians: pixel (x, y) takes
// tile[(y % 4) * 4 + (x % 4)]; neighbours, across the wrap too, are 4 sixteenths apart or more.
std::array<float, kPcfTileSize * kPcfTileSize> pcf_rotation_tile();

}  // namespace twinlight::core
