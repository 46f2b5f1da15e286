#include "backend_legacy/color_pass.hpp"

#include "backend_legacy/blended_draw.hpp"
#include "backend_legacy/combiners.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {
namespace {

// No volume: one unit, geometry from display lists.
void color_pass_plain(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                      const LookupTextures& tex, DrawSet set) {
  bind_unit(d, 0, tex.get(Table::kLightColor), true);
  combine(d, GL_MODULATE, GL_TEXTURE, GL_CONSTANT, 2.0f);
  draw_all(
      d, plan, lists, [&](const core::DrawItem& item) { set_albedo_constant(d, 0, item.albedo); },
      set);
  reset_units(d, 1);
}

// Volumes: three units; the per-vertex colour's alpha is the volume blend.
void color_pass_volumes(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                        const LookupTextures& tex, DrawSet set) {
  bind_unit(d, 0, tex.get(Table::kLightColor), true);
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  unit_mix_toward_texture_by_primary_alpha(d, 1, tex.get(Table::kDarkColor));
  bind_unit(d, 2, tex.white(), false);
  combine(d, GL_MODULATE, GL_PREVIOUS, GL_CONSTANT, 2.0f);
  draw_blended(
      d, plan, lists, [](const core::DrawItem& item, float b) { return glm::vec4(item.albedo, b); },
      [&](const core::DrawItem& item) { set_albedo_constant(d, 2, item.albedo); }, set);
  reset_units(d, 3);
}

}  // namespace

void unit_mix_toward_texture_by_primary_alpha(Gl14Device& d, int unit, GLuint texture) {
  bind_unit(d, unit, texture, true);
  combine(d, GL_INTERPOLATE, GL_TEXTURE, GL_PREVIOUS, 1.0f);       // a0 * a2 + a1 * (1 - a2)
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);  // a2: the vertex's volume blend
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
}

void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex, DrawSet set) {
  begin_pass(d, plan, set != DrawSet::kBlended);
  disable_lighting(d);  // the sun is its own pass (sun_pass.hpp)
  d.gl.Color4f(1, 1, 1, 1);
  if (plan.volumes.empty()) {
    color_pass_plain(d, plan, lists, tex, set);
  } else {
    color_pass_volumes(d, plan, lists, tex, set);
  }
}

}  // namespace twinlight::legacy
