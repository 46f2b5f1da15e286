// lookup_table_cache.hpp: the legacy frame's lookup tables (the four sphere tables, the two sun
// cubes and the lit cube), kept from one frame to the next while their inputs stay the same: a camera that does not
// turn under a rig and sun that do not change bakes them once. Inputs are compared bit for bit,
// never by a hash, so a table is reused only where baking it again would give the same bytes.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/sh/sh.hpp"
#include "core/sh/sphere_lut.hpp"
#include "core/sh/sun_cube.hpp"

namespace twinlight::core {

class LookupTableCache {
 public:
  // bake_sphere_lut_set(light, dark, size, gain), baked again only when an input differs.
  const SphereLutSet& sphere_luts(const Sh9& light, const Sh9& dark, int size, float gain);
  // bake_sun_cube(dir, radiance, gain, size) at the colour and the AOV gain, baked again only when
  // an input differs.
  const std::array<SunCube, 2>& sun_cubes(const glm::vec3& dir, const glm::vec3& radiance,
                                          float color_gain, float aov_gain, int size);
  // bake_lit_cube(view_sh, dir, radiance, exposure, size), baked again only when an input differs.
  const LitCube& lit_cube(const Sh9& view_sh, const glm::vec3& dir, const glm::vec3& radiance,
                          float exposure, int size);
  // Bakes so far (the sphere set counts one, the sun cubes one, the lit cube one).
  int bakes() const { return bakes_; }

 private:
  struct SphereKey {
    Sh9 light, dark;
    int size;
    float gain;
  };
  struct CubeKey {
    glm::vec3 dir, radiance;
    float color_gain, aov_gain;
    int size;
  };
  std::optional<SphereKey> sphere_key_;
  SphereLutSet spheres_;
  SphereLutBasis sphere_basis_;  // of sphere_key_->size, made once a size
  struct LitKey {
    Sh9 light;
    glm::vec3 dir, radiance;
    float exposure;
    int size;
  };
  // Every texel's direction of a cube of `size` (sun_cube_directions), made once a size.
  const std::vector<glm::vec3>& cube_directions(int size);
  std::optional<CubeKey> cube_key_;
  std::array<SunCube, 2> cubes_;
  std::optional<LitKey> lit_key_;
  LitCube lit_;
  std::vector<glm::vec3> cube_directions_;
  int cube_directions_size_ = 0;
  CubeBasis cube_basis_;  // of cube_basis_size_'s directions, made once a size
  int cube_basis_size_ = 0;
  int bakes_ = 0;
};

}  // namespace twinlight::core
