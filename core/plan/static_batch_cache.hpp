// static_batch_cache.hpp: the legacy batches of a scene, built on first use and shared by every
// frame planned for the same geometry. A scene's geometry_revision is unique in the process
// (next_geometry_revision), so it names the geometry; a hash of every object's matrix, mesh,
// material and cookie, the object, material and volume counts and the cell size are checked too,
// so an object moved between frames is rebatched even where the revision was not bumped.
#pragma once

#include <cstdint>
#include <memory>
#include <tuple>

#include "core/plan/static_batches.hpp"

namespace twinlight::core {

// What batches are kept by: the geometry revision, what names the objects' placements, the
// object, material and volume counts, whether a drop shadow is planned, the cell size.
using StaticBatchKey = std::tuple<uint64_t, uint64_t, size_t, size_t, size_t, bool, float>;

// Thread-safe; keeps the last few scenes' batches.
std::shared_ptr<const StaticBatches> cached_static_batches(const Scene& scene,
                                                           const StaticBatchSettings& settings);

// A PlanCache's hold on its scene's batches. While `objects_version` (ObjectBoundsCache::version,
// which follows every object's mesh, matrix, material and cookie) and the rest of the key stay
// the same, the batches are returned without hashing the objects again; otherwise
// cached_static_batches decides.
class StaticBatchCache {
 public:
  std::shared_ptr<const StaticBatches> get(const Scene& scene, const StaticBatchSettings& settings,
                                           uint64_t objects_version);

 private:
  StaticBatchKey key_{};  // with the objects' version in the placements' place
  std::shared_ptr<const StaticBatches> batches_;
};

}  // namespace twinlight::core
