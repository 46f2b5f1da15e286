// shadow_passes.hpp: the drop shadow in the fixed-function picture, and the `shadow` AOV (the sun
// itself, shadowed per pixel, is sun_pass.hpp).
//   drop pass: the receivers under the main character, multiplicative blending (ZERO, SRC_COLOR)
//              by 1 - strength (1 - drop): INTERPOLATE(compared drop map, white, strength). Two
//              user clip planes cut every fragment outside the box's thickness, so a pit below
//              or a wall above is not painted; the caster does not receive its own.
// The `shadow` AOV (1 lit, 0 shadowed, world x drop): the sun map's PCF taps (pcf_taps.hpp)
// times a step of n.l (lighting with a huge diffuse saturates to 1 where n.l > 0: a surface
// turned from the sun is shadowed, as in core's shadow_reference), grey; then the drop pass
// multiplies by the drop.
#pragma once

#include "backend_legacy/base_color_textures.hpp"
#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "backend_legacy/shadow_map_pass.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// `strength` 1 writes the drop itself (the AOV), plan.drop_shadow.strength darkens the colour.
void drop_shadow_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                      const ShadowMaps& maps, float strength);
// Draws the sun's shadow as grey (the AOV pass starts here, then drop_shadow_pass(.., 1)).
void sun_shadow_aov_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                         const ShadowMaps& maps, const LookupTextures& tex);
core::Aov decode_shadow(const std::vector<uint8_t>& rgba, const std::vector<float>& depth);

}  // namespace twinlight::legacy
