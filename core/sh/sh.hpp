// sh.hpp: order-2 (9-coefficient) spherical harmonics for the ambient light rigs.
//
// Basis and order: Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance
// Environment Maps", eq. 3: L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22 (index 0..8), the
// real basis WITHOUT the Condon-Shortley phase (every constant is positive):
//   Y00 = 0.282095                  Y1-1 = 0.488603 y    Y10 = 0.488603 z    Y11 = 0.488603 x
//   Y2-2 = 1.092548 xy   Y2-1 = 1.092548 yz   Y20 = 0.315392 (3z^2 - 1)
//   Y21 = 1.092548 xz    Y22 = 0.546274 (x^2 - y^2)
//
// NORMALISATION (the one place it is chosen): an `Sh9` holds the coefficients of the *ambient*
// function itself, `ambient(n) = sum_i c_i Y_i(n)`, where the exact ambient of a rig is
// `sum_k I_k c_k max(0, n . l_k)` (docs/sh-and-rigs.md). The coefficients are the exact (least-squares)
// projection of that function onto bands 0..2. A directional light is a delta of radiance
// I c, so c_lm = A_l I c Y_lm(l) with the clamped-cosine convolution A = {pi, 2pi/3, pi/4}; a rig
// given as radiance coefficients L_lm (sh9_radiance) is E / pi: c_lm = A_l / pi L_lm. A unit light
// seen head-on evaluates to 17/16 = 1.0625, not 1: the truncation error, which is bounded by
// kClampedCosineMaxError (3/32, reached at the horizon) per unit of light. We do not rescale:
// any rescaling would make the error larger elsewhere.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace twinlight::core {

using Sh9 = std::array<glm::vec3, 9>;  // RGB per coefficient
using Sh4 = std::array<glm::vec3, 4>;  // bands 0 and 1 only: the dark rig

// A_l for l = 0, 1, 2: the clamped cosine's zonal convolution (radiance SH -> irradiance SH).
inline constexpr std::array<float, 3> kCosineLobe = {3.14159265f, 2.09439510f, 0.78539816f};
// A_l / pi: radiance SH -> irradiance / pi, docs/scene-file.md's reading of sh9_radiance.
inline constexpr std::array<float, 3> kCosineLobeOverPi = {1.0f, 2.0f / 3.0f, 0.25f};
// max over n of |order-2 projection of max(0, n.l) - max(0, n.l)|, for a unit light. It is 3/32,
// at n.l = 0: 1/4 + (5/32)(3*0 - 1) = 3/32 where the exact value is 0.
inline constexpr float kClampedCosineMaxError = 3.0f / 32.0f;

std::array<float, 9> sh_basis(const glm::vec3& n);
int sh_band(int index);  // 0 for index 0, 1 for 1..3, 2 for 4..8

// The ambient SH of one directional light of RGB radiance `radiance` coming from `from` (unit).
Sh9 sh_project_directional(const glm::vec3& from, const glm::vec3& radiance);
// Radiance coefficients (R&H order, sh9_radiance in a scene file) to ambient: E(n) / pi.
Sh9 sh_from_radiance(const Sh9& radiance);

glm::vec3 sh_eval(const Sh9& c, const glm::vec3& n);
glm::vec3 sh_eval(const Sh4& c, const glm::vec3& n);

Sh9 sh_add(const Sh9& a, const Sh9& b);
// (1 - t) a + t b, coefficient by coefficient: the ambient blends the same way (SH is linear).
Sh9 sh_blend(const Sh9& a, const Sh9& b, float t);
Sh4 sh_truncate4(const Sh9& c);
Sh9 sh_pad9(const Sh4& c);  // bands 0-1 of c, band 2 zero

// The coefficients of g(n) = f(R^T n), i.e. f with every light direction d moved to R d.
// Exact: bands do not mix under rotation, and the quadrature below integrates the degree-4
// products of band-2 functions exactly.
Sh9 sh_rotate(const Sh9& c, const glm::mat3& rotation);

// The coefficients as the polynomial a shader evaluates without any constant of its own:
// f(n) = p0 + p1 y + p2 z + p3 x + p4 xy + p5 yz + p6 (3z^2 - 1) + p7 xz + p8 (x^2 - y^2).
Sh9 sh_polynomial(const Sh9& c);
Sh4 sh_polynomial(const Sh4& c);

}  // namespace twinlight::core
