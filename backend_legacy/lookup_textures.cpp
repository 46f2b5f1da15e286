#include "backend_legacy/lookup_textures.hpp"

#include "core/sh/normal_cube.hpp"

namespace twinlight::legacy {
namespace {

constexpr int kCubeSize = 32;

void set_linear_clamp(Gl14Device& d, GLenum target) {
  d.gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  d.gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  d.gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  d.gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace

LookupTextures::~LookupTextures() {
  d_.gl.DeleteTextures(int(Table::kCount), tables_);
  d_.gl.DeleteTextures(int(SunTable::kCount), suns_);
  d_.gl.DeleteTextures(1, &white_);
  d_.gl.DeleteTextures(1, &cube_);
}

void LookupTextures::init() {
  auto& gl = d_.gl;
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.GenTextures(1, &white_);
  gl.BindTexture(GL_TEXTURE_2D, white_);
  const uint8_t white[4] = {255, 255, 255, 255};
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  set_linear_clamp(d_, GL_TEXTURE_2D);

  gl.GenTextures(1, &cube_);
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, cube_);
  const auto faces = core::bake_normal_cube(kCubeSize);
  for (int f = 0; f < 6; ++f) {
    gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB8, kCubeSize, kCubeSize, 0, GL_RGB,
                  GL_UNSIGNED_BYTE, faces[f].data());
  }
  set_linear_clamp(d_, GL_TEXTURE_CUBE_MAP);
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

void LookupTextures::upload(Table t, const core::SphereLut& lut) {
  auto& gl = d_.gl;
  GLuint& tex = tables_[int(t)];
  int& size = sizes_[int(t)];
  if (!tex) gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_2D, tex);
  if (size != lut.size) {
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, lut.size, lut.size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  lut.rgba.data());
    set_linear_clamp(d_, GL_TEXTURE_2D);
    size = lut.size;
  } else {
    gl.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, lut.size, lut.size, GL_RGBA, GL_UNSIGNED_BYTE,
                     lut.rgba.data());
  }
}

void LookupTextures::upload(SunTable t, const core::SunCube& cube) {
  auto& gl = d_.gl;
  GLuint& tex = suns_[int(t)];
  int& size = sun_sizes_[int(t)];
  if (!tex) gl.GenTextures(1, &tex);
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex);
  for (int f = 0; f < 6; ++f) {
    const GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X + f;
    if (size != cube.size) {
      gl.TexImage2D(face, 0, GL_RGBA8, cube.size, cube.size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    cube.rgba[f].data());
    } else {
      gl.TexSubImage2D(face, 0, 0, 0, cube.size, cube.size, GL_RGBA, GL_UNSIGNED_BYTE,
                       cube.rgba[f].data());
    }
  }
  if (size != cube.size) set_linear_clamp(d_, GL_TEXTURE_CUBE_MAP);
  size = cube.size;
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
}

void bind_sphere_texgen(Gl14Device& d) {
  auto& gl = d.gl;
  // R carries n.z into the matrix's q row; Q stays the current coordinate, 1.
  for (GLenum c : {GL_S, GL_T, GL_R}) gl.TexGeni(c, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Enable(GL_TEXTURE_GEN_R);
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadMatrixf(core::sphere_lut_texture_matrix().data());  // stereographic, q = 1 + n.z
  gl.MatrixMode(GL_MODELVIEW);
}

void bind_cube_texgen(Gl14Device& d) {
  auto& gl = d.gl;
  for (GLenum c : {GL_S, GL_T, GL_R}) gl.TexGeni(c, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  gl.Enable(GL_TEXTURE_GEN_S);
  gl.Enable(GL_TEXTURE_GEN_T);
  gl.Enable(GL_TEXTURE_GEN_R);
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
}

void unbind_texgen(Gl14Device& d) {
  auto& gl = d.gl;
  gl.Disable(GL_TEXTURE_GEN_S);
  gl.Disable(GL_TEXTURE_GEN_T);
  gl.Disable(GL_TEXTURE_GEN_R);
  gl.MatrixMode(GL_TEXTURE);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
}

}  // namespace twinlight::legacy
