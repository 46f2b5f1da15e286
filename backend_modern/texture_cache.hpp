// texture_cache.hpp: the scene's base-colour textures as GL_SRGB8_ALPHA8 with mipmaps (the texture
// unit decodes sRGB before filtering), uploaded once per geometry revision of the plan. glTF's
// default sampler: repeat, trilinear.
#pragma once

#include <vector>

#include "backend_modern/gl_device.hpp"
#include "core/base/scene.hpp"

namespace twinlight::modern {

class TextureCache {
 public:
  explicit TextureCache(GlDevice& d) : d_(d) {}
  ~TextureCache();
  void sync(const std::vector<core::Texture>* textures, uint64_t revision);
  GLuint at(int texture) const { return textures_.at(texture); }

 private:
  void release();
  GlDevice& d_;
  std::vector<GLuint> textures_;
  uint64_t revision_ = 0;
};

}  // namespace twinlight::modern
