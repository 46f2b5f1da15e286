// base_color_pass.hpp: the base-colour texel, last. core::shade_color multiplies the texel into
// the *clipped* sum of ambient and sun, and the sum only exists in the framebuffer, after the colour
// and sun passes (the unorm buffer clips it there). So the textured draws are drawn once more
// (depth LEQUAL, no depth writes) with multiplicative blending (ZERO, SRC_COLOR), the texel alone on
// unit kBaseColorUnit, whose texture coordinates the display lists carry. Untextured draws are
// not drawn; with no textured draw the pass draws nothing.
#pragma once

#include "backend_legacy/base_color_textures.hpp"
#include "backend_legacy/display_lists.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

void base_color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                     const BaseColorTextures& base);

}  // namespace twinlight::legacy
