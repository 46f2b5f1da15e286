// legacy_backend.hpp: the Wii-class fixed-function backend, reached only through core::Backend.
// Its loader stops at OpenGL 1.4 (no shader entry point exists for it to call).
#pragma once

#include <memory>

#include "core/plan/backend.hpp"

namespace twinlight::legacy {

// The smallest framebuffer side a platform should give this backend. GL 1.4 has no framebuffer
// object, so shadow maps are drawn in framebuffer-sized tiles and copied out: on a 1x1 frame a
// 512 map was 262,144 tiles, each drawing every caster. Frames smaller than the framebuffer are
// drawn in its lower-left corner.
inline constexpr int kMinFramebufferSide = 512;

core::Result<std::unique_ptr<core::Backend>> create_backend(const core::GetProcAddress& gpa);

}  // namespace twinlight::legacy
