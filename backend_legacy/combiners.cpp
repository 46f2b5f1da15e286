#include "backend_legacy/combiners.hpp"

#include "backend_legacy/lookup_textures.hpp"

namespace twinlight::legacy {

void combine(Gl14Device& d, GLenum op, GLenum src0, GLenum src1, float scale) {
  auto& gl = d.gl;
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, op);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, src0);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, src1);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scale);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
}

void interpolate_from_texture(Gl14Device& d, GLenum src1, GLenum src2, GLenum operand2) {
  auto& gl = d.gl;
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, src1);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, src2);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, operand2);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
}

void pass_previous_rgb(Gl14Device& d) {
  auto& gl = d.gl;
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
}

void bind_unit(Gl14Device& d, int unit, GLuint texture, bool sphere_texgen) {
  d.gl.ActiveTexture(GL_TEXTURE0 + unit);
  d.gl.Enable(GL_TEXTURE_2D);
  d.gl.BindTexture(GL_TEXTURE_2D, texture);
  if (sphere_texgen) bind_sphere_texgen(d);
}

void bind_cube_unit(Gl14Device& d, int unit, GLuint texture) {
  d.gl.ActiveTexture(GL_TEXTURE0 + unit);
  d.gl.Enable(GL_TEXTURE_CUBE_MAP);
  d.gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
  bind_cube_texgen(d);
}

void reset_unit(Gl14Device& d, int unit) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0 + unit);
  unbind_texgen(d);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
  gl.Disable(GL_TEXTURE_CUBE_MAP);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.Disable(GL_TEXTURE_2D);
}

void reset_units(Gl14Device& d, int count) {
  for (int unit = count - 1; unit >= 0; --unit) reset_unit(d, unit);
}

void set_albedo_constant(Gl14Device& d, int unit, const glm::vec3& albedo) {
  const float c[4] = {albedo.r, albedo.g, albedo.b, 1.0f};
  d.gl.ActiveTexture(GL_TEXTURE0 + unit);
  d.gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
}

}  // namespace twinlight::legacy
