// legacy_scene_box_cache.hpp: legacy_shadow_scene_box kept across frames. Each object's box in
// light space is kept; only those of objects that moved are made again (every one when the sun
// turned or the objects' bounds were rebuilt), and the scene's box is reduced from them, in
// object order as legacy_shadow_scene_box does, only when one changed. The box is then exactly
// legacy_shadow_scene_box(scene).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/object_bounds_cache.hpp"
#include "core/shadows/legacy_shadow_fit.hpp"

namespace twinlight::core {

class LegacySceneBoxCache {
 public:
  // `objects`: updated for `scene` this frame (ObjectBoundsCache::update).
  const LegacyShadowSceneBox& update(const Scene& scene, const ObjectBoundsCache& objects);

 private:
  bool valid_ = false;
  uint64_t objects_version_ = 0;
  glm::vec3 sun_from_{0.0f};
  std::vector<Bounds> boxes_;  // per object, in light space
  LegacyShadowSceneBox box_;
};

}  // namespace twinlight::core
