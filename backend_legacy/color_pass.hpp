// color_pass.hpp: the picture, in one fixed-function pass. Two combiner units implement
// core::shade_color:
//   unit 0: sphere table (clamp(exposure * ambient / 2)) x albedo (texture-env colour), RGB_SCALE 2
//   unit 1: + primary colour, the per-vertex sun (material albedo x light I c exposure x n.l)
// The framebuffer then holds clamp(albedo (ambient + direct) exposure) in linear 8 bits; the
// readback applies the sRGB curve by table (core/tone_map.hpp).
#pragma once

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "core/frame_plan.hpp"

namespace legacy {

void color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                const LookupTextures& tex);

}  // namespace legacy
