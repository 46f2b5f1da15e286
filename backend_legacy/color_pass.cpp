#include "backend_legacy/color_pass.hpp"

#include "backend_legacy/blended_draw.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {
namespace {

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
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
}

void bind_unit(Gl14Device& d, int unit, GLuint texture, bool sphere_texgen) {
  d.gl.ActiveTexture(GL_TEXTURE0 + unit);
  d.gl.Enable(GL_TEXTURE_2D);
  d.gl.BindTexture(GL_TEXTURE_2D, texture);
  if (sphere_texgen) bind_sphere_texgen(d);
}

void reset_unit(Gl14Device& d, int unit) {
  auto& gl = d.gl;
  gl.ActiveTexture(GL_TEXTURE0 + unit);
  unbind_texgen(d);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.Disable(GL_TEXTURE_2D);
}

void reset_units(Gl14Device& d, int count) {
  for (int unit = count - 1; unit >= 0; --unit) reset_unit(d, unit);
}

// The base-colour unit multiplies the clipped lit colour by the draw's texel (core::shade_color),
// white where a draw has no texture. Units between the lighting units and it stay disabled, and a
// disabled unit passes the previous colour through. Set up only when some draw has a texture.
class BaseColorUnit {
 public:
  BaseColorUnit(Gl14Device& d, const core::FramePlan& plan, const BaseColorTextures& base,
                GLuint white)
      : d_(d), base_(base), white_(white) {
    for (const core::DrawItem& item : plan.draws) on_ = on_ || item.texture >= 0;
    if (!on_) return;
    bind_unit(d_, kBaseColorUnit, white_, false);
    combine(d_, GL_MODULATE, GL_PREVIOUS, GL_TEXTURE, 1.0f);
  }
  ~BaseColorUnit() {
    if (on_) reset_unit(d_, kBaseColorUnit);
  }
  void bind(const core::DrawItem& item) const {
    if (!on_) return;
    d_.gl.ActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
    d_.gl.BindTexture(GL_TEXTURE_2D, item.texture >= 0 ? base_.at(item.texture) : white_);
  }

 private:
  Gl14Device& d_;
  const BaseColorTextures& base_;
  GLuint white_;
  bool on_ = false;
};

void set_albedo_constant(Gl14Device& d, int unit, const glm::vec3& albedo) {
  const float c[4] = {albedo.r, albedo.g, albedo.b, 1.0f};
  d.gl.ActiveTexture(GL_TEXTURE0 + unit);
  d.gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
}

// No volume: two units, geometry from display lists, albedo as the lit material.
void color_pass_plain(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                      const LookupTextures& tex, const BaseColorTextures& base) {
  bind_unit(d, 0, tex.get(Table::kLightColor), true);
  combine(d, GL_MODULATE, GL_TEXTURE, GL_CONSTANT, 2.0f);
  bind_unit(d, 1, tex.white(), false);
  combine(d, GL_ADD, GL_PREVIOUS, GL_PRIMARY_COLOR, 1.0f);
  const BaseColorUnit texel(d, plan, base, tex.white());
  auto& gl = d.gl;
  draw_all(d, plan, lists, [&](const core::DrawItem& item) {
    const float albedo[4] = {item.albedo.r, item.albedo.g, item.albedo.b, 1.0f};
    gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, albedo);
    set_albedo_constant(d, 0, item.albedo);
    texel.bind(item);
  });
  reset_units(d, 2);
}

// Volumes: four units, the per-vertex colour is (albedo, blend) through GL_COLOR_MATERIAL.
void color_pass_volumes(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                        const LookupTextures& tex, const BaseColorTextures& base) {
  auto& gl = d.gl;
  bind_unit(d, 0, tex.get(Table::kLightColor), true);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  unit_mix_toward_texture_by_primary_alpha(d, 1, tex.get(Table::kDarkColor));
  bind_unit(d, 2, tex.white(), false);
  combine(d, GL_MODULATE, GL_PREVIOUS, GL_CONSTANT, 2.0f);
  bind_unit(d, 3, tex.white(), false);
  combine(d, GL_ADD, GL_PREVIOUS, GL_PRIMARY_COLOR, 1.0f);
  const BaseColorUnit texel(d, plan, base, tex.white());
  gl.ColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
  gl.Enable(GL_COLOR_MATERIAL);
  draw_blended(
      d, plan, lists, [](const core::DrawItem& item, float b) { return glm::vec4(item.albedo, b); },
      [&](const core::DrawItem& item) {
        set_albedo_constant(d, 2, item.albedo);
        texel.bind(item);
      });
  gl.Disable(GL_COLOR_MATERIAL);
  reset_units(d, 4);
}

}  // namespace

void unit_mix_toward_texture_by_primary_alpha(Gl14Device& d, int unit, GLuint texture) {
  bind_unit(d, unit, texture, true);
  combine(d, GL_INTERPOLATE, GL_TEXTURE, GL_PREVIOUS, 1.0f);       // a0 * a2 + a1 * (1 - a2)
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);  // a2: the vertex's volume blend
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
}

void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex, const BaseColorTextures& base) {
  begin_pass(d, plan);
  // With a shadow map the sun is added by its own pass (shadow_passes.hpp): the ambient alone here.
  enable_sun(d, plan, plan.legacy_shadow.enabled ? 0.0f : plan.exposure);
  if (plan.volumes.empty()) {
    color_pass_plain(d, plan, lists, tex, base);
  } else {
    color_pass_volumes(d, plan, lists, tex, base);
  }
  disable_lighting(d);
}

}  // namespace twinlight::legacy
