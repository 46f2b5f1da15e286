#include "core/sh/tone_map.hpp"

#include <algorithm>
#include <cmath>

namespace twinlight::core {

float srgb_oetf(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgb_eotf(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

uint8_t tone_map_to_srgb8(float linear, float exposure) {
  const float e = srgb_oetf(std::clamp(linear * exposure, 0.0f, 1.0f));
  return static_cast<uint8_t>(std::lround(e * 255.0f));
}

const std::array<uint8_t, 256>& linear8_to_srgb8_table() {
  static const std::array<uint8_t, 256> table = [] {
    std::array<uint8_t, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = tone_map_to_srgb8(i / 255.0f, 1.0f);
    return t;
  }();
  return table;
}

const std::array<uint8_t, 65536>& linear16_to_srgb8_table() {
  static const std::array<uint8_t, 65536> table = [] {
    std::array<uint8_t, 65536> t{};
    for (int i = 0; i < 65536; ++i) t[i] = tone_map_to_srgb8(i / 65535.0f, 1.0f);
    return t;
  }();
  return table;
}

}  // namespace twinlight::core

namespace twinlight::core {

glm::vec3 shade_color(const glm::vec3& albedo, const glm::vec3& ambient, const glm::vec3& direct,
                      float exposure, const glm::vec3& texel) {
  const glm::vec3 a = albedo * glm::clamp(ambient * exposure, 0.0f, 2.0f);
  const glm::vec3 d = glm::min(albedo * direct * exposure, glm::vec3(1.0f));
  return texel * glm::clamp(a + d, 0.0f, 1.0f);
}

}  // namespace twinlight::core
