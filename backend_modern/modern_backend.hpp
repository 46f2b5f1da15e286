// modern_backend.hpp: the OpenGL 4.5 core backend, reached only through core::Backend.
#pragma once

#include <memory>

#include "core/plan/backend.hpp"

namespace twinlight::modern {

// Loads GL 4.5 core entry points from `gpa` for the current context. Fails (kNoGl) when the
// context is older than 4.5.
core::Result<std::unique_ptr<core::Backend>> create_backend(const core::GetProcAddress& gpa);

}  // namespace twinlight::modern
