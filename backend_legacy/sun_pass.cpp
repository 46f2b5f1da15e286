#include "backend_legacy/sun_pass.hpp"

#include "backend_legacy/combiners.hpp"
#include "backend_legacy/overlay.hpp"
#include "backend_legacy/pcf_taps.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {

void sun_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const LookupTextures& tex, const ShadowMaps& maps, DrawSet set) {
  begin_overlay(d, GL_SRC_ALPHA, GL_ONE);
  disable_lighting(d);
  d.gl.Color4f(1, 1, 1, 1);  // alpha 1: lit, where no map is planned
  const int taps = bind_pcf_taps(d, plan, maps);
  const int sun_unit = taps;
  bind_cube_unit(d, sun_unit, tex.get(SunTable::kColor));
  combine(d, GL_MODULATE, GL_TEXTURE, GL_CONSTANT, float(plan.sun_combiner_scale));
  draw_all(
      d, plan, lists,
      [&](const core::DrawItem& item) { set_albedo_constant(d, sun_unit, item.albedo); }, set);
  reset_unit(d, sun_unit);
  unbind_pcf_taps(d, taps);
  end_overlay(d);
}

}  // namespace twinlight::legacy
