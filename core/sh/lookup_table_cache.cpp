#include "core/sh/lookup_table_cache.hpp"

#include <cstring>
#include <type_traits>

namespace twinlight::core {
namespace {

// Bit-for-bit equality of two keys made of floats and ints, which have no padding between them.
template <class Key>
bool same_bits(const std::optional<Key>& cached, const Key& now) {
  static_assert(std::is_trivially_copyable_v<Key> && sizeof(Key) % sizeof(float) == 0);
  return cached && std::memcmp(&*cached, &now, sizeof(Key)) == 0;
}

}  // namespace

const SphereLutSet& LookupTableCache::sphere_luts(const Sh9& light, const Sh9& dark, int size,
                                                  float gain) {
  static_assert(sizeof(SphereKey) == 2 * sizeof(Sh9) + sizeof(int) + sizeof(float));
  const SphereKey key{light, dark, size, gain};
  if (!same_bits(sphere_key_, key)) {
    if (!sphere_key_ || sphere_key_->size != size) sphere_basis_ = sphere_lut_basis(size);
    spheres_ = bake_sphere_lut_set(light, dark, size, gain, sphere_basis_);
    sphere_key_ = key;
    ++bakes_;
  }
  return spheres_;
}

const std::array<SunCube, 2>& LookupTableCache::sun_cubes(const glm::vec3& dir,
                                                         const glm::vec3& radiance,
                                                         float color_gain, float aov_gain,
                                                         int size) {
  static_assert(sizeof(CubeKey) == 2 * sizeof(glm::vec3) + 2 * sizeof(float) + sizeof(int));
  const CubeKey key{dir, radiance, color_gain, aov_gain, size};
  if (!same_bits(cube_key_, key)) {
    if (!cube_key_ || cube_key_->size != size) cube_directions_ = sun_cube_directions(size);
    cubes_ = bake_sun_cube_pair(dir, radiance, color_gain, aov_gain, size, cube_directions_);
    cube_key_ = key;
    ++bakes_;
  }
  return cubes_;
}

}  // namespace twinlight::core
