// lookup_textures.hpp: the textures of the fixed-function path: the two per-frame SH sphere tables
// (colour and AOV encodings, core/sphere_lut.hpp), the normal cube, and a 1x1 white texture that
// keeps a combiner unit enabled. Also the texgen that indexes a sphere table by the eye normal.
#pragma once

#include "backend_legacy/gl14_device.hpp"
#include "core/sphere_lut.hpp"

namespace legacy {

class LookupTextures {
 public:
  explicit LookupTextures(Gl14Device& d) : d_(d) {}
  ~LookupTextures();
  void init();
  // Uploads a table; the texture is made at the first upload and resized when the size changes.
  void upload_color(const core::SphereLut& lut) { upload(color_, color_size_, lut); }
  void upload_aov(const core::SphereLut& lut) { upload(aov_, aov_size_, lut); }
  GLuint color() const { return color_; }
  GLuint aov() const { return aov_; }
  GLuint white() const { return white_; }
  GLuint normal_cube() const { return cube_; }

 private:
  void upload(GLuint& tex, int& size, const core::SphereLut& lut);
  Gl14Device& d_;
  GLuint color_ = 0, aov_ = 0, white_ = 0, cube_ = 0;
  int color_size_ = 0, aov_size_ = 0;
};

// On the active unit: GL_NORMAL_MAP texgen on S and T and core's stereographic texture matrix,
// so (s/q, t/q) = core::sphere_lut_coord(n) with n the eye-space normal.
void bind_sphere_texgen(Gl14Device& d);
// On the active unit: GL_NORMAL_MAP texgen on S, T, R with an identity texture matrix.
void bind_cube_texgen(Gl14Device& d);
void unbind_texgen(Gl14Device& d);

}  // namespace legacy
