// color_pass.hpp: the ambient half of the picture, in one fixed-function pass: combiner units
// implement the ambient term of core::shade_color. Without volumes, one unit:
//   unit 0: sphere table (clamp(exposure * ambient / 2)) x albedo (texture-env colour), RGB_SCALE 2
// With volumes, three (the talk's two rigs mixed per vertex, as the Wii's TEV would):
//   unit 0: light table;  unit 1: INTERPOLATE toward the dark table by the primary alpha (the
//   per-vertex volume blend from core); unit 2: x albedo, RGB_SCALE 2.
// The sun is added per pixel by its own pass (sun_pass.hpp), the base-colour texel multiplies the
// clipped sum after both (base_color_pass.hpp), and the readback applies the sRGB curve.
#pragma once

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "backend_legacy/scene_draw.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// DrawSet::kAll clears the frame; kBlended draws the draws a volume reaches over the frame the
// one-pass lit chain drew for the others (lit_pass.hpp).
void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex, DrawSet set = DrawSet::kAll);

// On unit `unit`: INTERPOLATE(this unit's texture, previous, primary alpha), the volume mix.
void unit_mix_toward_texture_by_primary_alpha(Gl14Device& d, int unit, GLuint texture);

}  // namespace twinlight::legacy
