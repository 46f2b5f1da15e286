#include "core/shadows/legacy_scene_box_cache.hpp"

#include <cstring>

namespace twinlight::core {

const LegacyShadowSceneBox& LegacySceneBoxCache::update(const Scene& scene,
                                                        const ObjectBoundsCache& objects) {
  const bool same_sun = std::memcmp(&sun_from_, &scene.sun.from, sizeof(glm::vec3)) == 0;
  if (valid_ && same_sun && objects.version() == objects_version_) return box_;
  // moved() lists one update's moves: it is enough only when no other update came between.
  const bool all = !valid_ || !same_sun || objects.rebuilt() ||
                   objects.version() != objects_version_ + 1 ||
                   boxes_.size() != scene.objects.size();
  const glm::mat4 light = legacy_shadow_light_basis(scene.sun.from);
  if (all) {
    boxes_.resize(scene.objects.size());
    for (size_t i = 0; i < boxes_.size(); ++i)
      boxes_[i] = legacy_shadow_object_box(scene, scene.objects[i], light);
  } else {
    for (uint32_t i : objects.moved())
      boxes_[i] = legacy_shadow_object_box(scene, scene.objects[i], light);
  }
  // The reduction of legacy_shadow_scene_box, in the same order (glm::min and max keep the first
  // of two equal values, so the order decides which zero a box's -0 / +0 edge keeps).
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Bounds& b : boxes_) {
    lo = glm::min(glm::min(lo, b.min), b.max);
    hi = glm::max(glm::max(hi, b.min), b.max);
  }
  box_ = {lo, hi};
  valid_ = true;
  sun_from_ = scene.sun.from;
  objects_version_ = objects.version();
  return box_;
}

}  // namespace twinlight::core
