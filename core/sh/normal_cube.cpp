#include "core/sh/normal_cube.hpp"

#include <algorithm>
#include <cmath>

namespace twinlight::core {

glm::vec3 cube_face_direction(int face, float s, float t) {
  const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
  switch (face) {
    case 0:
      return glm::normalize(glm::vec3(1.0f, -tc, -sc));
    case 1:
      return glm::normalize(glm::vec3(-1.0f, -tc, sc));
    case 2:
      return glm::normalize(glm::vec3(sc, 1.0f, tc));
    case 3:
      return glm::normalize(glm::vec3(sc, -1.0f, -tc));
    case 4:
      return glm::normalize(glm::vec3(sc, -tc, 1.0f));
    default:
      return glm::normalize(glm::vec3(-sc, -tc, -1.0f));
  }
}

std::array<std::vector<uint8_t>, 6> bake_normal_cube(int size) {
  std::array<std::vector<uint8_t>, 6> faces;
  for (int f = 0; f < 6; ++f) {
    faces[f].resize(static_cast<size_t>(size) * size * 3);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const glm::vec3 n = cube_face_direction(f, (i + 0.5f) / size, (j + 0.5f) / size);
        for (int c = 0; c < 3; ++c) {
          const float e = std::clamp(n[c] * 0.5f + 0.5f, 0.0f, 1.0f);
          faces[f][3 * (static_cast<size_t>(j) * size + i) + c] =
              static_cast<uint8_t>(std::lround(e * 255.0f));
        }
      }
    }
  }
  return faces;
}

}  // namespace twinlight::core
