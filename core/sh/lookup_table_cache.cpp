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
    cubes_ = bake_sun_cube_pair(dir, radiance, color_gain, aov_gain, size, cube_directions(size));
    cube_key_ = key;
    ++bakes_;
  }
  return cubes_;
}

const LitCube& LookupTableCache::lit_cube(const Sh9& view_sh, const glm::vec3& dir,
                                          const glm::vec3& radiance, float exposure, int size) {
  static_assert(sizeof(LitKey) == sizeof(Sh9) + 2 * sizeof(glm::vec3) + sizeof(float) + sizeof(int));
  const LitKey key{view_sh, dir, radiance, exposure, size};
  if (!same_bits(lit_key_, key)) {
    lit_ = bake_lit_cube(view_sh, dir, radiance, exposure, size, cube_directions(size));
    lit_key_ = key;
    ++bakes_;
  }
  return lit_;
}

const std::vector<glm::vec3>& LookupTableCache::cube_directions(int size) {
  if (cube_directions_size_ != size) {
    cube_directions_ = sun_cube_directions(size);
    cube_directions_size_ = size;
  }
  return cube_directions_;
}

}  // namespace twinlight::core
