// aov_passes.hpp: the legacy path's AOVs, each from one extra fixed-function pass that isolates a
// term, read back in 8 bits and decoded on the CPU with the encoding the plan chose:
//   ambient: the full-range sphere table alone (GL_REPLACE), decoded by SphereLut::decode
//   direct:  the sun cube at direct_aov_gain alone (GL_REPLACE, per pixel, unshadowed)
//   normal:  the normal cube (texel = its own direction) under GL_NORMAL_MAP texgen
//   depth:   the depth buffer, linearised by core::linear_depth_from_window
//   volume:  the per-vertex blend from core as a grey vertex colour
// With volumes the ambient pass mixes the light and dark AOV tables by the vertex alpha.
#pragma once

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/lookup_textures.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

void ambient_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                  const LookupTextures& tex);
void direct_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                 const LookupTextures& tex);
void volume_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists);
void normal_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                 const LookupTextures& tex);

// Readback of the default framebuffer, rows flipped so row 0 is the top.
std::vector<uint8_t> read_rgba8(Gl14Device& d, int width, int height);
// At 16 bits a channel, the legacy colour buffer's own type (a memcpy in Mesa; a float read
// converts every pixel and took 28 ms at 640x480), into `buffer`, kept across frames; GL's row
// order (row 0 at the bottom). An 8-bit buffer's values come back widened exactly.
const std::vector<uint16_t>& read_rgba16_bottom_up(Gl14Device& d, int width, int height,
                                                   std::vector<uint16_t>& buffer);
std::vector<float> read_depth(Gl14Device& d, int width, int height);

// Decoders from the 8-bit framebuffer to float AOVs; `depth` (window depth, top row first) marks
// background pixels (depth 1), which get 0 as on the modern path.
core::Aov decode_ambient(const std::vector<uint8_t>& rgba, const std::vector<float>& depth,
                         const core::SphereLut& lut);
core::Aov decode_direct(const std::vector<uint8_t>& rgba, const std::vector<float>& depth,
                        float gain);
core::Aov decode_normal(const std::vector<uint8_t>& rgba, const std::vector<float>& depth);
core::Aov decode_depth(const std::vector<float>& depth, float near, float far);
core::Aov decode_volume(const std::vector<uint8_t>& rgba, const std::vector<float>& depth);

}  // namespace twinlight::legacy
