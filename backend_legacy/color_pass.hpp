// color_pass.hpp: the picture, in one fixed-function pass: combiner units implement
// core::shade_color. Without volumes, two units:
//   unit 0: sphere table (clamp(exposure * ambient / 2)) x albedo (texture-env colour), RGB_SCALE 2
//   unit 1: + primary colour, the per-vertex sun (material albedo x light I c exposure x n.l)
// With volumes, four (the talk's two rigs mixed per vertex, as the Wii's TEV would):
//   unit 0: light table;  unit 1: INTERPOLATE toward the dark table by the primary alpha (the
//   per-vertex volume blend from core); unit 2: x albedo, RGB_SCALE 2; unit 3: + primary colour.
// The framebuffer then holds clamp(albedo (ambient + direct) exposure) in linear 8 bits; the
// readback applies the sRGB curve by table (core/sh/tone_map.hpp). Where a draw has a base-colour
// texture, unit kBaseColorUnit (4) multiplies that sum by the linear texel; units between stay
// disabled and pass the colour through.
#pragma once

#include "backend_legacy/base_color_textures.hpp"
#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex, const BaseColorTextures& base);

// On unit `unit`: INTERPOLATE(this unit's texture, previous, primary alpha), the volume mix.
void unit_mix_toward_texture_by_primary_alpha(Gl14Device& d, int unit, GLuint texture);

}  // namespace twinlight::legacy
