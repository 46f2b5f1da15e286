// program.hpp: a GLSL program from the embedded shaders, with #defines put after #version.
#pragma once

#include <string>

#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"

namespace twinlight::modern {

core::Result<GLuint> build_program(GlDevice& d, const char* vertex_name, const char* fragment_name,
                                   const std::string& defines);
// A compute program of one embedded shader.
core::Result<GLuint> build_compute_program(GlDevice& d, const char* name, const std::string& defines);

}  // namespace twinlight::modern
