// matrix_lanes.hpp: glm's float matrix products for plan_frame's per-draw loop, four lanes at a
// time in one SIMD register (GCC and Clang vector extensions). Each lane does the very operations
// of glm's scalar code in its order, with nothing reassociated, so every result is the same to the
// bit as glm's wherever the compiler fuses no multiply-add into either (GCC in ISO C++ mode, as
// core builds, never does; nor does any compiler for x86-64 without FMA).
#pragma once

#include <cstring>

#include <glm/glm.hpp>

namespace twinlight::core::matrix_lanes {

using Lanes = float __attribute__((vector_size(16)));

inline Lanes lanes(const glm::vec4& v) {
  Lanes r;
  std::memcpy(&r, &v, sizeof(r));
  return r;
}

inline glm::vec4 to_vec4(Lanes l) {
  glm::vec4 v;
  std::memcpy(&v, &l, sizeof(v));
  return v;
}

inline glm::vec3 to_vec3(Lanes l) {
  return glm::vec3(l[0], l[1], l[2]);
}

// glm's mat4 * mat4: each column ((a0 b.x + a1 b.y) + a2 b.z) + a3 b.w.
inline void mul(const Lanes a[4], const glm::mat4& b, Lanes out[4]) {
  for (int j = 0; j < 4; ++j) out[j] = ((a[0] * b[j].x + a[1] * b[j].y) + a[2] * b[j].z) + a[3] * b[j].w;
}

// glm::cross on the first three lanes: (x.y y.z - y.y x.z, x.z y.x - y.z x.x, x.x y.y - y.x x.y).
inline Lanes cross(Lanes x, Lanes y) {
  const Lanes x_yzx = __builtin_shufflevector(x, x, 1, 2, 0, 3);
  const Lanes x_zxy = __builtin_shufflevector(x, x, 2, 0, 1, 3);
  const Lanes y_yzx = __builtin_shufflevector(y, y, 1, 2, 0, 3);
  const Lanes y_zxy = __builtin_shufflevector(y, y, 2, 0, 1, 3);
  return x_yzx * y_zxy - y_yzx * x_zxy;
}

// The normal matrix of the 3x3 part of columns m: the inverse transpose is the cofactor matrix
// over the determinant, whose columns are cross products of the matrix's columns (glm's dot:
// x + y + z of the products).
inline glm::mat3 inverse_transpose(const Lanes m[3]) {
  const Lanes bc = cross(m[1], m[2]), ca = cross(m[2], m[0]), ab = cross(m[0], m[1]);
  const Lanes p = m[0] * bc;
  const float s = 1.0f / ((p[0] + p[1]) + p[2]);
  return glm::mat3(to_vec3(bc * s), to_vec3(ca * s), to_vec3(ab * s));
}

// glm's mat4 * vec4: (m0 v.x + m1 v.y) + (m2 v.z + m3 v.w).
inline glm::vec4 mul(const Lanes m[4], const glm::vec4& v) {
  return to_vec4((m[0] * v.x + m[1] * v.y) + (m[2] * v.z + m[3] * v.w));
}

}  // namespace twinlight::core::matrix_lanes
