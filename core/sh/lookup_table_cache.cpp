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
    spheres_ = bake_sphere_lut_set(light, dark, size, gain);
    sphere_key_ = key;
    ++bakes_;
  }
  return spheres_;
}

const SunCube& LookupTableCache::sun_cube(int slot, const glm::vec3& dir,
                                          const glm::vec3& radiance, float gain, int size) {
  static_assert(sizeof(CubeKey) == 2 * sizeof(glm::vec3) + sizeof(float) + sizeof(int));
  const CubeKey key{dir, radiance, gain, size};
  if (!same_bits(cube_keys_[slot], key)) {
    cubes_[slot] = bake_sun_cube(dir, radiance, gain, size);
    cube_keys_[slot] = key;
    ++bakes_;
  }
  return cubes_[slot];
}

}  // namespace twinlight::core
