// sun_cube.hpp: the legacy path's per-pixel sun. The sun's lobe I c max(0, n.l) is baked on the
// CPU each frame into a cube map over view-space normals and looked up through GL_NORMAL_MAP
// texgen, as the ambient is through the sphere table: the fixed-function path then lights the sun
// per pixel with no shader.
//
// Why a cube map and not another sphere table: the cube lookup divides by the major axis per pixel,
// so it reads the direction of the interpolated normal whatever its length, which is what the modern
// shader's normalize() does. The sphere table's stereographic divide by (1 + n.z) is not scale
// invariant, and across the long triangles of a coarse mesh the interpolated normal is short.
//
// Texel = clamp(gain * I c max(0, n.l)), RGB8, alpha 255. The colour encoding takes
// gain = exposure / combiner_scale, and the combiner multiplies back by combiner_scale (1, 2 or 4,
// GL_RGB_SCALE's values) together with the albedo; the AOV encoding takes 1 / max channel of I c.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/sh/sh.hpp"

namespace twinlight::core {

struct SunCube {
  int size = 0;
  std::array<std::vector<uint8_t>, 6> rgba;  // faces +X, -X, +Y, -Y, +Z, -Z; row 0 = t = 0
  float gain = 1.0f;
  // The value a texel at the centre of (face, i, j) stands for, before encoding.
  glm::vec3 decode(const uint8_t* rgb) const { return glm::vec3(rgb[0], rgb[1], rgb[2]) / (255.0f * gain); }
};

SunCube bake_sun_cube(const glm::vec3& sun_dir_view, const glm::vec3& radiance, float gain, int size);
// The direction of every texel of a cube of `size` (cube_face_direction), face by face, row by row.
std::vector<glm::vec3> sun_cube_directions(int size);
// bake_sun_cube at two gains (the colour and the AOV cube), n.l taken once per texel from the
// directions of its size (sun_cube_directions(size)): the same bytes.
std::array<SunCube, 2> bake_sun_cube_pair(const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                                          float gain_a, float gain_b, int size,
                                          const std::vector<glm::vec3>& directions);

// The lit cube: the ambient and the sun together, for a legacy main pass that lights in one pass
// (FramePlan::lit_cube). Texel = clamp(min(exposure A, 2) + exposure I c max(0, n.l)) / scale,
// A = sh_eval(view_sh, n), scale the smallest of GL_RGB_SCALE's 1, 2, 4 that holds the largest
// texel (table.gain = exposure / scale). The ambient is clamped where the colour sphere table clamps
// it (exposure A / 2 <= 1), so with a sun of exposure x peak <= 2 no texel clips at scale 4. The
// pass blends from the sphere table in the cube's encoding, A_t x 2 / scale, to this texel by the
// sun's visibility v and multiplies by scale x albedo: v = 0 gives 2 a A_t, the two-pass ambient;
// v = 1 gives a exposure (A + I c max(0, n.l)), the ambient plus the unshadowed sun.
struct LitCube {
  SunCube table;
  int scale = 4;
};
LitCube bake_lit_cube(const Sh9& view_sh, const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                      float exposure, int size, const std::vector<glm::vec3>& directions);
// The SH basis (sh_basis) at each of `directions`: what a lit cube evaluates every texel with.
using CubeBasis = std::vector<std::array<float, 9>>;
CubeBasis cube_basis(const std::vector<glm::vec3>& directions);
// The same cube from the basis of its directions (cube_basis): the same bytes, without
// evaluating the basis again, as a view that turns every frame bakes it every frame.
LitCube bake_lit_cube(const Sh9& view_sh, const glm::vec3& sun_dir_view, const glm::vec3& radiance,
                      float exposure, int size, const std::vector<glm::vec3>& directions,
                      const CubeBasis& basis);

// The smallest of GL_RGB_SCALE's 1, 2, 4 that holds exposure * (the sun's largest channel), so
// the 8-bit table keeps as many of its steps as the sun needs; 4 when nothing does (clipped).
int sun_combiner_scale(const glm::vec3& radiance, float exposure);

}  // namespace twinlight::core
