// legacy_texture.hpp: a base-colour texture made ready for the Wii-class path. That path has no
// sRGB texture format (GL 1.4), so the texels are decoded to linear here, on the CPU, and stored
// as linear 8-bit; a side over the path's limit (1024 texels, as the Wii's 1024x1024 maximum) is
// first reduced by OpenImageIO, filtered in linear light. The modern path samples the sRGB bytes
// as they are (GL_SRGB8_ALPHA8) and decodes them in the texture unit.
#pragma once

#include "core/base/scene.hpp"

namespace twinlight::core {

inline constexpr int kLegacyMaxTextureSide = 1024;

// Linear RGBA8, no side over max_side (aspect kept, each side rounded and at least 1).
Texture legacy_texture(const Texture& srgb, int max_side = kLegacyMaxTextureSide);

}  // namespace twinlight::core
