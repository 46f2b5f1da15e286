#include "core/plan/static_batch_cache.hpp"

#include <cstring>
#include <deque>
#include <mutex>
#include <tuple>

namespace twinlight::core {
namespace {

// Every object's placement, mesh, material and cookie, hashed from their bits: an object moved
// or repainted without a revision bump must not be drawn from its old batch. A pass over the
// objects' matrices (0.6 MB for 10k objects) is far cheaper than drawing a stale town.
uint64_t placements_hash(const Scene& scene) {
  uint64_t h = 0x9E3779B97F4A7C15ull;
  auto mix = [&h](uint64_t v) {
    h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xBF58476D1CE4E5B9ull;
  };
  for (const Object& o : scene.objects) {
    uint64_t words[8];
    std::memcpy(words, &o.world, sizeof(words));
    for (uint64_t w : words) mix(w);
    mix(uint64_t(uint32_t(o.mesh)) << 32 | uint32_t(o.material));
    mix(o.shadow_cookie);
  }
  return h;
}

// `objects`: what names the objects' placements (a hash of them, or a cache's version).
StaticBatchKey key_of(const Scene& scene, const StaticBatchSettings& settings, uint64_t objects) {
  return {scene.geometry_revision, objects,
          scene.objects.size(),    scene.materials.size(),
          scene.volumes.size(),    scene.drop_shadow.has_value(),
          settings.cell_size};
}

// Two: a test or a tool alternating between two scenes does not rebuild every frame, and a large
// town's merged geometry (tens of MB) is not held for long after its scene is gone.
constexpr size_t kKept = 2;

}  // namespace

std::shared_ptr<const StaticBatches> cached_static_batches(const Scene& scene,
                                                           const StaticBatchSettings& settings) {
  static std::mutex mutex;
  static std::deque<std::pair<StaticBatchKey, std::shared_ptr<const StaticBatches>>> kept;
  const StaticBatchKey key = key_of(scene, settings, placements_hash(scene));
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

std::shared_ptr<const StaticBatches> StaticBatchCache::get(const Scene& scene,
                                                           const StaticBatchSettings& settings,
                                                           uint64_t objects_version) {
  const StaticBatchKey key = key_of(scene, settings, objects_version);
  if (batches_ && key == key_) return batches_;
  batches_ = cached_static_batches(scene, settings);
  key_ = key;
  return batches_;
}

}  // namespace twinlight::core
