#include "backend_modern/texture_cache.hpp"

#include <algorithm>
#include <bit>

namespace twinlight::modern {

TextureCache::~TextureCache() {
  release();
}

void TextureCache::release() {
  if (!textures_.empty()) d_.gl.DeleteTextures(GLsizei(textures_.size()), textures_.data());
  textures_.clear();
}

void TextureCache::sync(const std::vector<core::Texture>* textures, uint64_t revision) {
  const size_t count = textures ? textures->size() : 0;
  if (revision == revision_ && count == textures_.size()) return;
  release();
  auto& gl = d_.gl;
  for (size_t i = 0; i < count; ++i) {
    const core::Texture& t = (*textures)[i];
    GLuint id = 0;
    gl.CreateTextures(GL_TEXTURE_2D, 1, &id);
    const int levels = std::bit_width(unsigned(std::max(t.width, t.height)));
    gl.TextureStorage2D(id, levels, GL_SRGB8_ALPHA8, t.width, t.height);
    gl.TextureSubImage2D(id, 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    gl.GenerateTextureMipmap(id);
    gl.TextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TextureParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TextureParameteri(id, GL_TEXTURE_WRAP_T, GL_REPEAT);
    textures_.push_back(id);
  }
  revision_ = revision;
}

}  // namespace twinlight::modern
