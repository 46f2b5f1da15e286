// sphere_lut.hpp: the legacy path's per-frame ambient lookup, baked on the CPU from the
// view-space SH. A texel (s, t) of an N x N texture stands for the view-space normal
// (2s - 1, 2t - 1, sqrt(1 - x^2 - y^2)) on the front hemisphere; texels outside the unit disk
// hold the value at the disk's rim (z = 0), where the lookup is expected to err (the talk's
// "visual artifacts at steep angles at the edge of the screen"). Row 0 is t = 0 (y = -1), as
// glTexImage2D takes it. GL_NORMAL_MAP texgen plus the texture matrix diag(0.5) + 0.5 index it.
//
// 8 bits are tight, so each channel is stored affinely over the range it actually takes:
//   value = lo + (byte / 255) * scale.
// The AOV table uses the full range [min, max] of the ambient over the texture; the colour table
// stores clamp(gain * ambient, 0, 1) (lo = 0, scale = 1 / gain) for the combiner chain.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/sh.hpp"

namespace core {

struct SphereLut {
  int size = 0;
  std::vector<uint8_t> rgba;  // size * size * 4, alpha 255
  glm::vec3 lo{0.0f};
  glm::vec3 scale{1.0f};
  glm::vec3 decode(const uint8_t* rgb) const {
    return lo + glm::vec3(rgb[0], rgb[1], rgb[2]) / 255.0f * scale;
  }
};

glm::vec3 sphere_lut_normal(float s, float t);  // texture coordinate -> view-space normal
SphereLut bake_sphere_lut_range(const Sh9& view_sh, int size);
SphereLut bake_sphere_lut_gain(const Sh9& view_sh, int size, float gain);

}  // namespace core
