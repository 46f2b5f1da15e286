#include "backend_legacy/color_pass.hpp"

#include "backend_legacy/scene_draw.hpp"

namespace legacy {
namespace {

void unit0_table_times_albedo(Gl14Device& d, GLuint table) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Enable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, table);
  bind_sphere_texgen(d);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
}

void unit1_plus_primary(Gl14Device& d, GLuint white) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE1);
  gl.Enable(GL_TEXTURE_2D);
  gl.BindTexture(GL_TEXTURE_2D, white);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
}

void reset_units(Gl14Device& d) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE1);
  gl.Disable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.ActiveTexture(GL_TEXTURE0);
  unbind_texgen(d);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.Disable(GL_TEXTURE_2D);
}

}  // namespace

void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex) {
  begin_pass(d, plan);
  enable_sun(d, plan, plan.exposure);
  unit0_table_times_albedo(d, tex.color());
  unit1_plus_primary(d, tex.white());
  auto& gl = d.gl;
  draw_all(d, plan, lists, [&](const core::DrawItem& item) {
    const float albedo[4] = {item.albedo.r, item.albedo.g, item.albedo.b, 1.0f};
    gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, albedo);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, albedo);
  });
  reset_units(d);
  disable_lighting(d);
}

}  // namespace legacy
