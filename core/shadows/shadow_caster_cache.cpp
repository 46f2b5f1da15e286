#include "core/shadows/shadow_caster_cache.hpp"

#include <glm/geometric.hpp>

namespace twinlight::core {

ObjectHandle ObjectTable::create(int scene_object) {
  uint32_t i;
  if (!free_.empty()) {
    i = free_.back();
    free_.pop_back();
  } else {
    i = uint32_t(slots_.size());
    slots_.emplace_back();
  }
  Slot& s = slots_[i];
  s.alive = true;
  s.record = std::make_unique<Record>(Record{scene_object});
  ++live_;
  return {i, s.generation};
}

void ObjectTable::destroy(ObjectHandle h) {
  if (!valid(h)) return;
  slots_[h.index].alive = false;
  ++slots_[h.index].generation;  // every handle to it stops validating now
  dying_[0].push_back(h.index);
  --live_;
}

bool ObjectTable::valid(ObjectHandle h) const {
  return h.index < slots_.size() && slots_[h.index].alive &&
         slots_[h.index].generation == h.generation;
}

int ObjectTable::scene_object(ObjectHandle h) const {
  return slots_[h.index].record->scene_object;
}

void ObjectTable::end_frame() {
  for (uint32_t i : dying_[1]) {
    slots_[i].record.reset();
    free_.push_back(i);
  }
  dying_[1].swap(dying_[0]);
  dying_[0].clear();
}

void ObjectTable::clear() {
  slots_.clear();
  free_.clear();
  dying_[0].clear();
  dying_[1].clear();
  live_ = 0;
}

void ShadowCasterCache::begin_frame(uint64_t level, const glm::vec3& camera, int cascades,
                                    bool alternate, float cut_distance) {
  reason_ = Refresh::kAlternation;
  if (!started_) {
    reason_ = Refresh::kFirstFrame;
  } else if (level != level_) {
    reason_ = Refresh::kLevelChange;
  } else if (glm::distance(camera, last_camera_) > cut_distance) {
    reason_ = Refresh::kCameraCut;
  } else if (int(lists_.size()) != cascades) {
    reason_ = Refresh::kCascadesChanged;
  }
  if (reason_ != Refresh::kAlternation) {
    lists_.assign(cascades, {});
    have_.assign(cascades, false);
  }
  if (reason_ == Refresh::kLevelChange || reason_ == Refresh::kFirstFrame) {
    table_.clear();
    handles_.clear();
  }
  due_.assign(cascades, true);
  for (int c = 1; alternate && c < cascades; ++c) {
    // Cascade 2 (c = 1) on even frames, cascade 3 on odd ones; a cascade with no list yet is due.
    due_[c] = !have_[c] || (frame_ % 2) == uint64_t((c - 1) % 2);
  }
  level_ = level;
  last_camera_ = camera;
  started_ = true;
}

void ShadowCasterCache::store(int cascade, std::vector<ObjectHandle> list) {
  lists_[cascade] = std::move(list);
  have_[cascade] = true;
}

std::vector<int> ShadowCasterCache::cached(int cascade, int* stale) const {
  std::vector<int> out;
  out.reserve(lists_[cascade].size());
  int bad = 0;
  for (ObjectHandle h : lists_[cascade]) {
    if (table_.valid(h)) {
      out.push_back(table_.scene_object(h));
    } else {
      ++bad;
    }
  }
  if (stale) *stale = bad;
  return out;
}

void ShadowCasterCache::end_frame() {
  table_.end_frame();
  ++frame_;
}

}  // namespace twinlight::core
