#include "backend_legacy/base_color_textures.hpp"

#include "core/scene_io/legacy_texture.hpp"

namespace twinlight::legacy {

BaseColorTextures::~BaseColorTextures() {
  release();
}

void BaseColorTextures::release() {
  if (!textures_.empty()) d_.gl.DeleteTextures(GLsizei(textures_.size()), textures_.data());
  textures_.clear();
}

void BaseColorTextures::sync(const std::vector<core::Texture>* textures, uint64_t revision) {
  const size_t count = textures ? textures->size() : 0;
  if (revision == revision_ && count == textures_.size()) return;
  release();
  auto& gl = d_.gl;
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t i = 0; i < count; ++i) {
    const core::Texture t = core::legacy_texture((*textures)[i]);
    GLuint id = 0;
    gl.GenTextures(1, &id);
    gl.BindTexture(GL_TEXTURE_2D, id);
    gl.TexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  t.rgba.data());
    textures_.push_back(id);
  }
  gl.BindTexture(GL_TEXTURE_2D, 0);
  revision_ = revision;
}

}  // namespace twinlight::legacy
