// base_color_textures.hpp: the scene's base-colour textures on the Wii-class path: decoded to
// linear 8-bit and held to 1024 texels a side by core::legacy_texture (GL 1.4 has no sRGB format),
// mipmapped by GL_GENERATE_MIPMAP, repeat, trilinear. They sit on one fixed texture unit,
// kBaseColorUnit, after every pass's lighting units: the display lists carry TEXCOORD_0 for
// that unit, so the unit number is compiled into them and must not move.
#pragma once

#include <vector>

#include "backend_legacy/gl14_device.hpp"
#include "core/base/scene.hpp"

namespace twinlight::legacy {

inline constexpr int kBaseColorUnit = 5;  // after the sun pass's four PCF taps and its sun unit

class BaseColorTextures {
 public:
  explicit BaseColorTextures(Gl14Device& d) : d_(d) {}
  ~BaseColorTextures();
  void sync(const std::vector<core::Texture>* textures, uint64_t revision);
  GLuint at(int texture) const { return textures_.at(texture); }
  size_t size() const { return textures_.size(); }

 private:
  void release();
  Gl14Device& d_;
  std::vector<GLuint> textures_;
  uint64_t revision_ = 0;
};

}  // namespace twinlight::legacy
