#include "core/base/object_bounds_cache.hpp"

#include <cstring>

namespace twinlight::core {
namespace {

// Inline, branch-free over the 16 words (a memcmp call per object costs more than the compare).
bool same_bits(const glm::mat4& a, const glm::mat4& b) {
  uint32_t x[16], y[16];
  std::memcpy(x, &a, sizeof(x));
  std::memcpy(y, &b, sizeof(y));
  uint32_t diff = 0;
  for (int k = 0; k < 16; ++k) diff |= x[k] ^ y[k];
  return diff == 0;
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
  for (size_t i = 0; i < n; ++i) {
    mesh_[i] = scene.objects[i].mesh;
    world_[i] = scene.objects[i].world;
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
  for (size_t i = 0; i < mesh_.size(); ++i) {
    const Object& o = scene.objects[i];
    if (mesh_[i] == o.mesh && same_bits(world_[i], o.world)) continue;
    mesh_[i] = o.mesh;
    world_[i] = o.world;
    bounds_.set(i, transform_bounds(scene.meshes[o.mesh].bounds, o.world));
    moved_.push_back(uint32_t(i));
  }
  if (!moved_.empty()) ++version_;
  return bounds_;
}

}  // namespace twinlight::core
