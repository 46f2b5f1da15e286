// sphere_lut.hpp: the legacy path's per-frame ambient lookup, baked on the CPU from the
// view-space SH. Each texel stands for one view-space normal; GL_NORMAL_MAP texgen gives the eye
// normal n and the texture matrix (sphere_lut_texture_matrix) maps it to the texel.
//
// Parameterisation: stereographic from the -Z pole, X = n.x / (1 + n.z), Y = n.y / (1 + n.z),
// scaled so that |(X, Y)| <= kSphereLutRho fills the texture's inscribed disk. Why not the
// orthographic sphere map (s = 0.5 + 0.5 n.x)? Its resolution goes to zero at the rim, where
// perspective puts whole floors seen at a grazing angle (builtin:default's floor has view-space
// z = 0.22): measured 35 dB there against 57 dB in the front band. Stereographic resolution grows
// toward the rim instead, and rho = 1.5 reaches normals 22 degrees behind the silhouette
// (n.z >= -0.38), which perspective makes visible near the screen edge. The divide by (1 + n.z)
// is the texture matrix's q row: still plain GL 1.x texgen, no shader.
//
// Texels outside the disk hold the value at its rim. Row 0 is t = 0, as glTexImage2D takes it.
// 8 bits are tight, so each channel is stored affinely over the range it actually takes:
//   value = lo + (byte / 255) * scale.
// The AOV table uses the full range [min, max] of the ambient over the texture; the colour table
// stores clamp(gain * ambient, 0, 1) (lo = 0, scale = 1 / gain) for the combiner chain.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/sh/sh.hpp"

namespace twinlight::core {

struct SphereLut {
  int size = 0;
  std::vector<uint8_t> rgba;  // size * size * 4, alpha 255
  glm::vec3 lo{0.0f};
  glm::vec3 scale{1.0f};
  glm::vec3 decode(const uint8_t* rgb) const {
    return lo + glm::vec3(rgb[0], rgb[1], rgb[2]) / 255.0f * scale;
  }
};

inline constexpr float kSphereLutRho = 1.5f;  // stereographic radius at the texture's edge

glm::vec3 sphere_lut_normal(float s, float t);   // texture coordinate -> view-space normal
glm::vec2 sphere_lut_coord(const glm::vec3& n);  // view-space normal -> texture coordinate
// Column-major 4x4 texture matrix taking (n.x, n.y, n.z, 1) to (s q, t q, 0, q), q = 1 + n.z.
std::array<float, 16> sphere_lut_texture_matrix();
SphereLut bake_sphere_lut_range(const Sh9& view_sh, int size);

// The four tables of a legacy frame at once, each rig evaluated once: the light and dark rigs'
// shared-range pair (the AOV encoding) and both with `gain` (the colour encoding).
struct SphereLutSet {
  SphereLut light_range, dark_range, light_gain, dark_gain;
};
SphereLutSet bake_sphere_lut_set(const Sh9& light, const Sh9& dark, int size, float gain);
// The SH basis (sh_basis) at every texel's normal, row by row: what each bake of `size` evaluates.
using SphereLutBasis = std::vector<std::array<float, 9>>;
SphereLutBasis sphere_lut_basis(int size);
// The same set, from the basis of its size (sphere_lut_basis(size)): the same bytes.
SphereLutSet bake_sphere_lut_set(const Sh9& light, const Sh9& dark, int size, float gain,
                                 const SphereLutBasis& basis);

}  // namespace twinlight::core
