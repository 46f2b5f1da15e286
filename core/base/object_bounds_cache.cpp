#include "core/base/object_bounds_cache.hpp"

#include <cstring>

namespace twinlight::core {
namespace {

// Inline and branch-free, a column per SIMD register (GCC and Clang vector extensions): a
// memcmp call per object costs more than the compare.
using Words = uint32_t __attribute__((vector_size(16)));

bool same_bits(const glm::mat4& a, const glm::mat4& b) {
  Words x[4], y[4];
  std::memcpy(x, &a, sizeof(x));
  std::memcpy(y, &b, sizeof(y));
  const Words diff = ((x[0] ^ y[0]) | (x[1] ^ y[1])) | ((x[2] ^ y[2]) | (x[3] ^ y[3]));
  uint64_t halves[2];
  std::memcpy(halves, &diff, sizeof(halves));
  return (halves[0] | halves[1]) == 0;
}

bool same_bits(const Bounds& a, const Bounds& b) {
  return std::memcmp(&a, &b, sizeof(Bounds)) == 0;
}

}  // namespace

void ObjectBoundsCache::rebuild(const Scene& scene) {
  revision_ = scene.geometry_revision;
  mesh_bounds_.clear();
  for (const Mesh& m : scene.meshes) mesh_bounds_.push_back(m.bounds);
  const size_t n = scene.objects.size();
  mesh_.resize(n);
  world_.resize(n);
  material_.resize(n);
  cookie_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    mesh_[i] = scene.objects[i].mesh;
    world_[i] = scene.objects[i].world;
    material_[i] = scene.objects[i].material;
    cookie_[i] = scene.objects[i].shadow_cookie;
  }
  bounds_ = object_bounds(scene);
  valid_ = true;
  rebuilt_ = true;
  ++version_;
}

const BoundsSoA& ObjectBoundsCache::update(const Scene& scene) {
  bool same = valid_ && revision_ == scene.geometry_revision &&
              mesh_bounds_.size() == scene.meshes.size() && mesh_.size() == scene.objects.size();
  for (size_t m = 0; same && m < mesh_bounds_.size(); ++m) {
    same = same_bits(mesh_bounds_[m], scene.meshes[m].bounds);
  }
  moved_.clear();
  if (!same) {
    rebuild(scene);
    return bounds_;
  }
  rebuilt_ = false;
  bool repainted = false;
  for (size_t i = 0; i < mesh_.size(); ++i) {
    const Object& o = scene.objects[i];
    if (material_[i] != o.material || cookie_[i] != uint8_t(o.shadow_cookie)) {
      material_[i] = o.material;
      cookie_[i] = o.shadow_cookie;
      repainted = true;
    }
    if (mesh_[i] == o.mesh && same_bits(world_[i], o.world)) continue;
    mesh_[i] = o.mesh;
    world_[i] = o.world;
    bounds_.set(i, transform_bounds(scene.meshes[o.mesh].bounds, o.world));
    moved_.push_back(uint32_t(i));
  }
  if (!moved_.empty() || repainted) ++version_;
  return bounds_;
}

}  // namespace twinlight::core
