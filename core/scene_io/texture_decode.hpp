// texture_decode.hpp: a glTF image (PNG or JPEG bytes) to a core::Texture through OpenImageIO,
// read from memory. Sizes are checked from the image header before any pixel is decoded: a side
// over `max_side`, or a decoded size that would take the running total over `budget_bytes`, is
// refused, so that a small file cannot claim gigabytes. Problems come without the file name.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

inline constexpr int kMaxTextureSide = 4096;
inline constexpr uint64_t kMaxTextureBytes = 256ull << 20;  // all of a scene's textures together

// `*budget_bytes` is what the scene's textures may still take; it shrinks by this one's size.
Result<Texture> decode_texture(std::span<const uint8_t> encoded, const std::string& name,
                               int max_side, uint64_t* budget_bytes);

}  // namespace twinlight::core
