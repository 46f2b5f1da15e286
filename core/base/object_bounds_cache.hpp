// object_bounds_cache.hpp: the objects' world bounds (object_bounds) kept across frames. Each
// frame the scene is checked against what the bounds were made from: its geometry revision, every
// mesh's bounds and every object's mesh and world matrix, compared bit for bit (and its material
// and cookie, which version() follows too). An object that moved gets its bounds again; any other
// difference (another scene, a mesh changed, objects added or removed) rebuilds them all. The
// bounds are then exactly object_bounds(scene).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/culling.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

class ObjectBoundsCache {
 public:
  // The bounds of `scene` as it is now.
  const BoundsSoA& update(const Scene& scene);
  const BoundsSoA& bounds() const { return bounds_; }
  // Changes whenever update() finds the scene's objects differ from the last call (a mesh, a
  // world matrix, a material or a shadow cookie): what is made from the same objects (and nothing
  // else of the scene) may be kept while it holds.
  uint64_t version() const { return version_; }
  // What the last update() did: rebuilt every object's bounds, or made again those of moved().
  bool rebuilt() const { return rebuilt_; }
  const std::vector<uint32_t>& moved() const { return moved_; }

 private:
  void rebuild(const Scene& scene);

  bool valid_ = false;
  uint64_t revision_ = 0;
  std::vector<Bounds> mesh_bounds_;
  std::vector<int> mesh_;
  std::vector<int> material_;
  std::vector<uint8_t> cookie_;
  std::vector<glm::mat4> world_;
  BoundsSoA bounds_;
  uint64_t version_ = 0;
  bool rebuilt_ = false;
  std::vector<uint32_t> moved_;
};

}  // namespace twinlight::core
