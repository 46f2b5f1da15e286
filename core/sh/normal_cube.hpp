// normal_cube.hpp: a cube map whose texels hold their own direction, encoded n * 0.5 + 0.5 in
// RGB8. With GL_NORMAL_MAP texgen on S, T, R it turns the fixed-function path's eye-space normal
// into a colour: how the legacy backend writes its `normal` AOV without a shader.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace twinlight::core {

// The direction of texel coordinate (s, t) in [0, 1] on cube face `face` (0..5 = +X, -X, +Y,
// -Y, +Z, -Z), per the cube-map face selection table of the OpenGL specification.
glm::vec3 cube_face_direction(int face, float s, float t);
// Six faces of size x size RGB8 texels, row 0 = t = 0.
std::array<std::vector<uint8_t>, 6> bake_normal_cube(int size);

}  // namespace twinlight::core
