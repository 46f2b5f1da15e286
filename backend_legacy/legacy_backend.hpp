// legacy_backend.hpp: the Wii-class fixed-function backend, reached only through core::Backend.
// Its loader stops at OpenGL 1.4 (no shader entry point exists for it to call).
#pragma once

#include <memory>

#include "core/plan/backend.hpp"

namespace twinlight::legacy {

core::Result<std::unique_ptr<core::Backend>> create_backend(const core::GetProcAddress& gpa);

}  // namespace twinlight::legacy
