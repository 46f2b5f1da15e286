#include "backend_legacy/lit_pass.hpp"

#include "backend_legacy/combiners.hpp"
#include "backend_legacy/pcf_taps.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {
namespace {

// On the active unit: RGB = INTERPOLATE(texture, previous RGB, previous alpha), alpha passed on.
void blend_to_texture_by_previous_alpha(Gl14Device& d) {
  interpolate_from_texture(d, GL_PREVIOUS, GL_PREVIOUS, GL_SRC_ALPHA);
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
}

// The combiner's default for the source that blend_to_texture_by_previous_alpha moved.
void restore_interpolate_defaults(Gl14Device& d) {
  d.gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
}

}  // namespace

void lit_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const LookupTextures& tex, const ShadowMaps& maps) {
  begin_pass(d, plan);
  disable_lighting(d);
  d.gl.Color4f(1, 1, 1, 1);  // alpha 1: lit, where no map is planned
  // The sphere table A (exposure x ambient / 2) in the lit cube's encoding, A x 2 / scale: x 0.5
  // at scale 4, x 1 at 2, x 2 (RGB_SCALE) at 1, where the whole ambient stays below 1 / exposure.
  // Alpha = the vertex's 1 (unit 0's previous) until the taps replace it.
  const int scale = plan.lit_cube.scale;
  bind_unit(d, 0, tex.get(Table::kLightColor), true);
  combine(d, GL_MODULATE, GL_TEXTURE, GL_CONSTANT, scale == 1 ? 2.0f : 1.0f);
  const float k = scale == 4 ? 0.5f : 1.0f;
  const float factor[4] = {k, k, k, 1.0f};
  d.gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, factor);
  const int taps = bind_pcf_taps(d, plan, maps, 1, PcfInto::kAlpha);
  const int lit_unit = 1 + taps, albedo_unit = 2 + taps;
  bind_cube_unit(d, lit_unit, tex.get(SunTable::kLit));
  blend_to_texture_by_previous_alpha(d);
  bind_unit(d, albedo_unit, tex.white(), false);
  combine(d, GL_MODULATE, GL_PREVIOUS, GL_CONSTANT, float(scale));
  draw_all(
      d, plan, lists,
      [&](const core::DrawItem& item) { set_albedo_constant(d, albedo_unit, item.albedo); },
      DrawSet::kUnblended);
  reset_unit(d, albedo_unit);
  d.gl.ActiveTexture(GL_TEXTURE0 + lit_unit);
  restore_interpolate_defaults(d);
  reset_unit(d, lit_unit);
  unbind_pcf_taps(d, taps, 1);
  reset_unit(d, 0);
}

}  // namespace twinlight::legacy
