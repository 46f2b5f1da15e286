#include "core/scene_io/gltf_texture_transform.hpp"

#include <cmath>

namespace twinlight::core {
namespace {

double number(const tinygltf::Value& v, const std::string& what) {
  if (!v.IsNumber()) gltf_fail(what + " is not a number");
  const double d = v.GetNumberAsDouble();
  // Texture coordinates are floats: a value past float range would make them Inf.
  if (!std::isfinite(d) || std::abs(d) > 1e9)
    gltf_fail(what + " is not a finite number within +-1e9");
  return d;
}

glm::vec2 pair(const tinygltf::Value& v, const std::string& what) {
  if (!v.IsArray() || v.ArrayLen() != 2) gltf_fail(what + " is not an array of 2 numbers");
  return glm::vec2(number(v.Get(0), what + "[0]"), number(v.Get(1), what + "[1]"));
}

}  // namespace

std::optional<UvTransform> texture_transform(const tinygltf::ExtensionMap& extensions,
                                             const std::string& what) {
  auto found = extensions.find("KHR_texture_transform");
  if (found == extensions.end()) return std::nullopt;
  const tinygltf::Value& ext = found->second;
  const std::string at = what + " KHR_texture_transform";
  if (!ext.IsObject()) gltf_fail(at + " is not an object");
  glm::vec2 offset(0.0f), scale(1.0f);
  float rotation = 0.0f;
  UvTransform t;
  if (ext.Has("offset")) offset = pair(ext.Get("offset"), at + " offset");
  if (ext.Has("scale")) scale = pair(ext.Get("scale"), at + " scale");
  if (ext.Has("rotation"))
    rotation = static_cast<float>(number(ext.Get("rotation"), at + " rotation"));
  if (ext.Has("texCoord")) {
    const tinygltf::Value& tc = ext.Get("texCoord");
    if (!tc.IsInt() || tc.Get<int>() < 0) gltf_fail(at + " texCoord is not a non-negative integer");
    t.tex_coord = tc.Get<int>();
  }
  // The ratified extension's matrices, column-major as in its GLSL: T(offset) R(rotation) S(scale).
  const float c = std::cos(rotation), s = std::sin(rotation);
  const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 rotate(c, s, 0, -s, c, 0, 0, 0, 1);
  const glm::mat3 scaling(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  t.matrix = translation * rotate * scaling;
  return t;
}

}  // namespace twinlight::core
