// sun_pass.hpp: the sun, per pixel, added over the ambient picture. GL 1.4's combiner has no
// multiply-add, so "ambient + sun x shadow" is two passes: the colour pass draws the ambient, then
// this one draws every draw again (depth LEQUAL, no depth writes) with blending (SRC_ALPHA, ONE):
//   units 0 .. n-1: the sun map's PCF taps, their mean in alpha (pcf_taps.hpp; none without a map);
//   unit n:         the sun cube (core/sh/sun_cube.hpp) under GL_NORMAL_MAP texgen, x the albedo
//                   (texture-env colour), RGB_SCALE core's sun_combiner_scale: in RGB
//                   min(albedo x I c exposure x max(0, n.l), 1), as core::shade_color clips it;
// The blender multiplies that RGB by the taps' mean: the shadow is applied in the framebuffer's
// arithmetic, after the 8-bit table, not as another 8-bit combiner product.
#pragma once

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "backend_legacy/scene_draw.hpp"
#include "backend_legacy/shadow_map_pass.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// Over `set`'s draws: all of them, or those a volume reaches after the one-pass chain drew the rest.
void sun_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const LookupTextures& tex, const ShadowMaps& maps, DrawSet set = DrawSet::kAll);

}  // namespace twinlight::legacy
