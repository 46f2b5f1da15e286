// embedded.hpp: the modern path's GLSL, compiled into the binary from shaders/*.vert|frag.
#pragma once

#include <string_view>

namespace twinlight::shaders {

// The text of shaders/NAME ("forward.frag"), or empty when there is no such file.
std::string_view source(std::string_view name);

}  // namespace twinlight::shaders
