#include "core/sh/sphere_lut.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace twinlight::core {
namespace {

std::vector<glm::vec3> eval_texels(const Sh9& sh, int size) {
  std::vector<glm::vec3> v(static_cast<size_t>(size) * size);
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const float s = (i + 0.5f) / size, t = (j + 0.5f) / size;
      v[static_cast<size_t>(j) * size + i] = sh_eval(sh, sphere_lut_normal(s, t));
    }
  }
  return v;
}

// sh_eval's sum, from the texel's basis already evaluated.
std::vector<glm::vec3> eval_texels(const Sh9& sh, const SphereLutBasis& basis) {
  std::vector<glm::vec3> v(basis.size());
  for (size_t k = 0; k < basis.size(); ++k) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < 9; ++i) sum += sh[i] * basis[k][i];
    v[k] = sum;
  }
  return v;
}

// Round half up of a value in [0, 255] (what lround does there, without the libm call: this
// runs for every texel of four tables every frame).
uint8_t quantise(float x) {
  return static_cast<uint8_t>(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f);
}

SphereLut encode(const std::vector<glm::vec3>& v, int size, glm::vec3 lo, glm::vec3 scale) {
  SphereLut lut;
  lut.size = size;
  lut.lo = lo;
  lut.scale = scale;
  lut.rgba.resize(v.size() * 4);
  for (size_t k = 0; k < v.size(); ++k) {
    const glm::vec3 e = (v[k] - lo) / scale;
    lut.rgba[4 * k + 0] = quantise(e.r);
    lut.rgba[4 * k + 1] = quantise(e.g);
    lut.rgba[4 * k + 2] = quantise(e.b);
    lut.rgba[4 * k + 3] = 255;
  }
  return lut;
}

}  // namespace

glm::vec3 sphere_lut_normal(float s, float t) {
  glm::vec2 xy = glm::vec2(2.0f * s - 1.0f, 2.0f * t - 1.0f) * kSphereLutRho;
  const float rho = glm::length(xy);
  if (rho > kSphereLutRho) xy *= kSphereLutRho / rho;  // outside the disk: its rim
  const float r2 = glm::dot(xy, xy);
  return glm::vec3(2.0f * xy, 1.0f - r2) / (1.0f + r2);
}

glm::vec2 sphere_lut_coord(const glm::vec3& n) {
  const glm::vec2 xy = glm::vec2(n.x, n.y) / (1.0f + n.z);
  return 0.5f + 0.5f * xy / kSphereLutRho;
}

std::array<float, 16> sphere_lut_texture_matrix() {
  const float k = 0.5f / kSphereLutRho;
  // Rows: s = k x + 0.5 z + 0.5; t = k y + 0.5 z + 0.5; r = 0; q = z + 1. Stored column-major.
  return {k, 0, 0, 0, 0, k, 0, 0, 0.5f, 0.5f, 0, 1, 0.5f, 0.5f, 0, 1};
}

SphereLut bake_sphere_lut_range(const Sh9& view_sh, int size) {
  const std::vector<glm::vec3> v = eval_texels(view_sh, size);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& a : v) {
    lo = glm::min(lo, a);
    hi = glm::max(hi, a);
  }
  // A flat channel still needs a non-zero scale; 1e-4 keeps its decode exact to 8 bits.
  const glm::vec3 scale = glm::max(hi - lo, glm::vec3(1e-4f));
  return encode(v, size, lo, scale);
}

namespace {

std::pair<SphereLut, SphereLut> encode_pair(const std::vector<glm::vec3>& va,
                                            const std::vector<glm::vec3>& vb, int size) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto* v : {&va, &vb}) {
    for (const glm::vec3& x : *v) {
      lo = glm::min(lo, x);
      hi = glm::max(hi, x);
    }
  }
  const glm::vec3 scale = glm::max(hi - lo, glm::vec3(1e-4f));
  return {encode(va, size, lo, scale), encode(vb, size, lo, scale)};
}

}  // namespace

namespace {

SphereLutSet encode_set(const std::vector<glm::vec3>& vl, const std::vector<glm::vec3>& vd,
                        int size, float gain) {
  SphereLutSet s;
  std::tie(s.light_range, s.dark_range) = encode_pair(vl, vd, size);
  s.light_gain = encode(vl, size, glm::vec3(0.0f), glm::vec3(1.0f / gain));
  s.dark_gain = encode(vd, size, glm::vec3(0.0f), glm::vec3(1.0f / gain));
  return s;
}

}  // namespace

SphereLutSet bake_sphere_lut_set(const Sh9& light, const Sh9& dark, int size, float gain) {
  return encode_set(eval_texels(light, size), eval_texels(dark, size), size, gain);
}

SphereLutBasis sphere_lut_basis(int size) {
  SphereLutBasis basis(static_cast<size_t>(size) * size);
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const float s = (i + 0.5f) / size, t = (j + 0.5f) / size;
      basis[static_cast<size_t>(j) * size + i] = sh_basis(sphere_lut_normal(s, t));
    }
  }
  return basis;
}

SphereLutSet bake_sphere_lut_set(const Sh9& light, const Sh9& dark, int size, float gain,
                                 const SphereLutBasis& basis) {
  return encode_set(eval_texels(light, basis), eval_texels(dark, basis), size, gain);
}

}  // namespace twinlight::core
