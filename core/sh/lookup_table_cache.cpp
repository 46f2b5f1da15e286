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

// `value`, baked again by `bake` (and counted in `bakes`) when `key` differs from the cached one.
template <class Key, class Value, class Bake>
const Value& baked_for(std::optional<Key>& cached, Value& value, const Key& key, int& bakes,
                       const Bake& bake) {
  if (!same_bits(cached, key)) {
    value = bake();
    cached = key;
    ++bakes;
  }
  return value;
}

}  // namespace

const SphereLutSet& LookupTableCache::sphere_luts(const Sh9& light, const Sh9& dark, int size,
                                                  float gain) {
  static_assert(sizeof(SphereKey) == 2 * sizeof(Sh9) + sizeof(int) + sizeof(float));
  return baked_for(sphere_key_, spheres_, SphereKey{light, dark, size, gain}, bakes_, [&] {
    if (!sphere_key_ || sphere_key_->size != size) sphere_basis_ = sphere_lut_basis(size);
    return bake_sphere_lut_set(light, dark, size, gain, sphere_basis_);
  });
}

const std::array<SunCube, 2>& LookupTableCache::sun_cubes(const glm::vec3& dir,
                                                         const glm::vec3& radiance,
                                                         float color_gain, float aov_gain,
                                                         int size) {
  static_assert(sizeof(CubeKey) == 2 * sizeof(glm::vec3) + 2 * sizeof(float) + sizeof(int));
  return baked_for(cube_key_, cubes_, CubeKey{dir, radiance, color_gain, aov_gain, size}, bakes_,
                   [&] {
                     return bake_sun_cube_pair(dir, radiance, color_gain, aov_gain, size,
                                               cube_directions(size));
                   });
}

const LitCube& LookupTableCache::lit_cube(const Sh9& view_sh, const glm::vec3& dir,
                                          const glm::vec3& radiance, float exposure, int size) {
  static_assert(sizeof(LitKey) == sizeof(Sh9) + 2 * sizeof(glm::vec3) + sizeof(float) + sizeof(int));
  return baked_for(lit_key_, lit_, LitKey{view_sh, dir, radiance, exposure, size}, bakes_, [&] {
    if (cube_basis_size_ != size) {
      cube_basis_ = cube_basis(cube_directions(size));
      cube_basis_size_ = size;
    }
    return bake_lit_cube(view_sh, dir, radiance, exposure, size, cube_directions(size), cube_basis_);
  });
}

const std::vector<glm::vec3>& LookupTableCache::cube_directions(int size) {
  if (cube_directions_size_ != size) {
    cube_directions_ = sun_cube_directions(size);
    cube_directions_size_ = size;
  }
  return cube_directions_;
}

}  // namespace twinlight::core
