// tone_map.hpp: the one tone map of twinlight, written once here and mirrored by the modern
// shader (shaders/forward.frag) and the legacy readback table.
//
//   display = srgb_oetf(clamp(exposure * linear, 0, 1))
//
// A plain exposure-and-clip: the fixed-function path can apply the exposure and the clip in its
// combiners, so both backends give the same picture; only the sRGB curve is applied after the
// legacy path's readback, by a table (the role of the GameCube/Wii copy-out gamma): 65536 entries
// from its 16-bit colour buffer, 256 where a platform gives it 8 bits.
#pragma once

#include <array>
#include <cstdint>

namespace twinlight::core {

float srgb_oetf(float linear01);
float srgb_eotf(float encoded01);
uint8_t tone_map_to_srgb8(float linear, float exposure);
// linear 8-bit value (already exposed and clipped) -> sRGB 8-bit
const std::array<uint8_t, 256>& linear8_to_srgb8_table();
// The same from 16 bits: the legacy path's deeper colour buffer, whose darks do not band.
const std::array<uint8_t, 65536>& linear16_to_srgb8_table();

}  // namespace twinlight::core

#include <glm/glm.hpp>

namespace twinlight::core {

// The colour equation both backends implement (forward.frag; the legacy combiner chain): the
// ambient term held within [0, 2] and the sun term within [0, 1] after exposure, which is what
// the fixed-function path can represent (texture at RGB_SCALE 2, a clamped vertex colour); they
// only bite where the final clip at 1 mostly would anyway. A base-colour texel (linear) multiplies
// the clipped sum, as the legacy path's last combiner unit does. Returns linear [0, 1] before sRGB.
glm::vec3 shade_color(const glm::vec3& albedo, const glm::vec3& ambient, const glm::vec3& direct,
                      float exposure, const glm::vec3& texel = glm::vec3(1.0f));

}  // namespace twinlight::core
