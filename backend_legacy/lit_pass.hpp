// lit_pass.hpp: the main pass's ambient and shadowed sun in one pass over the geometry, where the
// plan baked a lit cube (core::FramePlan::legacy_one_pass). GL 1.4's combiner has no multiply-add,
// but "ambient + sun x shadow" is a blend between two tables by the shadow's visibility v:
//   unit 0:          the colour sphere table A under its texgen, in the lit cube's encoding:
//                    A x 2 / scale (the cube's GL_RGB_SCALE, core::LitCube::scale);
//   units 1 .. n:    the sun map's PCF taps, their mean v in alpha, RGB passed through
//                    (pcf_taps.hpp; none without a map, and v is the vertex alpha, 1);
//   unit n + 1:      the lit cube C (core/sh/sun_cube.hpp, bake_lit_cube) under GL_NORMAL_MAP
//                    texgen: INTERPOLATE(C, A x 2 / scale, v);
//   unit n + 2:      a white texture: x the albedo (texture-env colour), RGB_SCALE scale.
// So the pixel is 2 a A (1 - v) + a exposure (ambient + I c max(0, n.l)) v, clamped to 1: the
// colour pass's 2 a A plus the sun pass's shadowed sun, as the two passes add them where the
// plan could bake C (a sun within twice the exposure). The chain takes the draws no volume
// reaches (DrawSet::kUnblended); the colour and sun passes draw the others after it, since their
// blend of two tables by the vertex alpha leaves the chain no register for C.
#pragma once

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "backend_legacy/shadow_map_pass.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// The units the chain takes with `taps` PCF taps.
constexpr int lit_pass_units(int taps) { return taps + 3; }
// Clears the framebuffer and draws the main view's unblended draws once (begin_pass's state,
// depth writes on).
void lit_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const LookupTextures& tex, const ShadowMaps& maps);

}  // namespace twinlight::legacy
