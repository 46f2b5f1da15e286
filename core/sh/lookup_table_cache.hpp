// lookup_table_cache.hpp: the legacy frame's lookup tables (the four sphere tables and the two sun
// cubes), kept from one frame to the next while their inputs stay the same: a camera that does not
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
  int bakes() const { return bakes_; }  // bakes so far (the sphere set counts one, the cubes one)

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
  std::optional<CubeKey> cube_key_;
  std::array<SunCube, 2> cubes_;
  std::vector<glm::vec3> cube_directions_;  // of cube_key_->size, made once a size
  int bakes_ = 0;
};

}  // namespace twinlight::core
