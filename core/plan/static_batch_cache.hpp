// static_batch_cache.hpp: the legacy batches of a scene, built on first use and shared by every
// frame planned for the same geometry. A scene's geometry_revision is unique in the process
// (next_geometry_revision), so it names the geometry; a hash of every object's matrix, mesh,
// material and cookie, the object, material and volume counts and the cell size are checked too,
// so an object moved between frames is rebatched even where the revision was not bumped.
#pragma once

#include <memory>

#include "core/plan/static_batches.hpp"

namespace twinlight::core {

// Thread-safe; keeps the last few scenes' batches.
std::shared_ptr<const StaticBatches> cached_static_batches(const Scene& scene,
                                                           const StaticBatchSettings& settings);

}  // namespace twinlight::core
