#include "core/sh/sh.hpp"

#include <cmath>
#include <numbers>

namespace twinlight::core {
namespace {

constexpr float kY00 = 0.282094792f;  // 1 / (2 sqrt(pi))
constexpr float kY1 = 0.488602512f;   // sqrt(3 / (4 pi))
constexpr float kY2a = 1.092548431f;  // sqrt(15 / (4 pi))
constexpr float kY20 = 0.315391565f;  // sqrt(5 / (16 pi))
constexpr float kY22 = 0.546274215f;  // sqrt(15 / (16 pi))
constexpr std::array<float, 9> kBasisConstant = {kY00, kY1, kY1, kY1, kY2a, kY2a, kY20, kY2a, kY22};

// Gauss-Legendre nodes and weights on [-1, 1], 5 points: exact for z-polynomials of degree 9.
constexpr std::array<double, 5> kGlNode = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                           0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGlWeight = {0.2369268850561891, 0.4786286704993665,
                                             0.5688888888888889, 0.4786286704993665,
                                             0.2369268850561891};
constexpr int kPhiSteps = 9;  // exact for trigonometric polynomials of degree < 9

}  // namespace

std::array<float, 9> sh_basis(const glm::vec3& n) {
  const float x = n.x, y = n.y, z = n.z;
  return {kY00,
          kY1 * y,
          kY1 * z,
          kY1 * x,
          kY2a * x * y,
          kY2a * y * z,
          kY20 * (3.0f * z * z - 1.0f),
          kY2a * x * z,
          kY22 * (x * x - y * y)};
}

int sh_band(int index) {
  return index == 0 ? 0 : (index < 4 ? 1 : 2);
}

Sh9 sh_project_directional(const glm::vec3& from, const glm::vec3& radiance) {
  const std::array<float, 9> y = sh_basis(from);
  Sh9 c{};
  for (int i = 0; i < 9; ++i) c[i] = radiance * (kCosineLobe[sh_band(i)] * y[i]);
  return c;
}

Sh9 sh_from_radiance(const Sh9& radiance) {
  Sh9 c{};
  for (int i = 0; i < 9; ++i) c[i] = radiance[i] * kCosineLobeOverPi[sh_band(i)];
  return c;
}

glm::vec3 sh_eval(const Sh9& c, const glm::vec3& n) {
  const std::array<float, 9> y = sh_basis(n);
  glm::vec3 sum(0.0f);
  for (int i = 0; i < 9; ++i) sum += c[i] * y[i];
  return sum;
}

glm::vec3 sh_eval(const Sh4& c, const glm::vec3& n) {
  const std::array<float, 9> y = sh_basis(n);
  glm::vec3 sum(0.0f);
  for (int i = 0; i < 4; ++i) sum += c[i] * y[i];
  return sum;
}

Sh9 sh_add(const Sh9& a, const Sh9& b) {
  Sh9 c{};
  for (int i = 0; i < 9; ++i) c[i] = a[i] + b[i];
  return c;
}

Sh9 sh_blend(const Sh9& a, const Sh9& b, float t) {
  Sh9 c{};
  for (int i = 0; i < 9; ++i) c[i] = a[i] * (1.0f - t) + b[i] * t;
  return c;
}

Sh4 sh_truncate4(const Sh9& c) {
  return {c[0], c[1], c[2], c[3]};
}

Sh9 sh_pad9(const Sh4& c) {
  Sh9 p{};
  for (int i = 0; i < 4; ++i) p[i] = c[i];
  return p;
}

Sh9 sh_rotate(const Sh9& c, const glm::mat3& rotation) {
  // Project g(n) = f(R^T n) with a product quadrature (Gauss-Legendre in z, uniform in phi).
  const glm::dmat3 rt = glm::transpose(glm::dmat3(rotation));
  std::array<glm::dvec3, 9> acc{};
  for (int iz = 0; iz < 5; ++iz) {
    const double z = kGlNode[iz];
    const double s = std::sqrt(1.0 - z * z);
    for (int ip = 0; ip < kPhiSteps; ++ip) {
      const double phi = 2.0 * std::numbers::pi * (ip + 0.5) / kPhiSteps;
      const glm::dvec3 n(s * std::cos(phi), s * std::sin(phi), z);
      const double w = kGlWeight[iz] * 2.0 * std::numbers::pi / kPhiSteps;
      const glm::dvec3 f(sh_eval(c, glm::vec3(rt * n)));
      const std::array<float, 9> y = sh_basis(glm::vec3(n));
      for (int i = 0; i < 9; ++i) acc[i] += f * (w * y[i]);
    }
  }
  Sh9 out{};
  for (int i = 0; i < 9; ++i) out[i] = glm::vec3(acc[i]);
  return out;
}

Sh9 sh_polynomial(const Sh9& c) {
  Sh9 p{};
  for (int i = 0; i < 9; ++i) p[i] = c[i] * kBasisConstant[i];
  return p;
}

Sh4 sh_polynomial(const Sh4& c) {
  Sh4 p{};
  for (int i = 0; i < 4; ++i) p[i] = c[i] * kBasisConstant[i];
  return p;
}

}  // namespace twinlight::core
