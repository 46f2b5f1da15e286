#include "core/plan/static_batch_cache.hpp"

#include <deque>
#include <mutex>
#include <tuple>

namespace twinlight::core {
namespace {

using Key = std::tuple<uint64_t, size_t, size_t, size_t, bool, float>;

Key key_of(const Scene& scene, const StaticBatchSettings& settings) {
  return {scene.geometry_revision, scene.objects.size(),      scene.materials.size(),
          scene.volumes.size(),    scene.drop_shadow.has_value(), settings.cell_size};
}

// Two: a test or a tool alternating between two scenes does not rebuild every frame, and a large
// town's merged geometry (tens of MB) is not held for long after its scene is gone.
constexpr size_t kKept = 2;

}  // namespace

std::shared_ptr<const StaticBatches> cached_static_batches(const Scene& scene,
                                                           const StaticBatchSettings& settings) {
  static std::mutex mutex;
  static std::deque<std::pair<Key, std::shared_ptr<const StaticBatches>>> kept;
  const Key key = key_of(scene, settings);
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, batches] : kept)
      if (k == key) return batches;
  }
  auto built = std::make_shared<const StaticBatches>(build_static_batches(scene, settings));
  std::lock_guard<std::mutex> lock(mutex);
  kept.emplace_front(key, built);
  if (kept.size() > kKept) kept.pop_back();
  return built;
}

}  // namespace twinlight::core
