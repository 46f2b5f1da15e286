// consistency.hpp: docs/consistency.md's "What consistent means", computed one way for tests, bench and
// report. Two frames of the same plan, each with ambient, direct, normal and depth AOVs; the first
// is the reference (modern). Pixels count where both backends saw the same surface: at the same
// depth (within 0.5%) with normals within 25 degrees. The rasterisers agree but for rounding on
// silhouettes and at contact lines (a leg standing on the floor), and such pixels compare
// different surfaces, not lighting; their number is reported. The front band is the reference
// normal's z >= 0.3, the steep band the rest; both are reported. Colour is compared over the
// covered pixels too, and in Filament's terms over the whole frame.
#pragma once

#include <string>

#include "core/base/frame.hpp"
#include "core/reference/image_compare.hpp"

namespace twinlight::core {

struct ConsistencyReport {
  CompareStats ambient_front;
  CompareStats ambient_steep;
  CompareStats direct_front;
  CompareStats direct_all;
  // The sRGB colours in [0, 1], over the same covered pixels, where both frames have colour.
  CompareStats color;
  // Filament's golden-image terms, over the whole frame: the share of pixels whose colour differs
  // by more than 5/255 in any channel (Filament's bar for a golden on one backend is 0.1 %).
  double color_over_5_share = 0.0;
  size_t covered = 0;            // pixels both saw at the same depth
  size_t coverage_mismatch = 0;  // pixels one saw and the other did not, or at another depth
  std::string summary() const;   // one line with every figure
};

inline constexpr float kFrontNormalZ = 0.3f;

ConsistencyReport compare_backends(const Frame& reference, const Frame& test);
// The share of pixels of two RGBA8 images whose R, G or B differ by more than `threshold`.
double share_differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int threshold);

}  // namespace twinlight::core
