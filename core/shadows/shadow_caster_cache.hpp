// shadow_caster_cache.hpp: the state the talk's cascade alternation needs across frames.
// Cascade 1 is culled every frame; cascades 2 and 3 on alternate frames (2 on even frames, 3 on
// odd ones; 4.. follow the same parity), each reusing, on its other frames, the list it culled.
// A cached list holds handles (slot index + generation), never pointers, and every handle is
// checked against the object table before use, so an object deleted while cached is never drawn.
// Deletion is double-buffered: a deleted object is dead at once (its handle stops validating),
// but its record is freed one frame late, at the end of the next frame, when no list made
// before the deletion can still be in flight. Every cached list is dropped on a level change and
// on a camera cut (a jump of the camera beyond a threshold), so each cascade is culled afresh.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace twinlight::core {

struct ObjectHandle {
  uint32_t index = 0;
  uint32_t generation = 0;  // 0 is never valid
};

// The objects a cache refers to: per slot, a generation and a record (what the engine would
// hold for a placed object; here the scene object's index). Slots are reused after free.
class ObjectTable {
 public:
  ObjectHandle create(int scene_object);
  // Dead at once; the record is freed by the second end_frame() after this call.
  void destroy(ObjectHandle h);
  bool valid(ObjectHandle h) const;
  int scene_object(ObjectHandle h) const;  // only for a valid handle
  void end_frame();                        // frees the previous frame's deletions
  void clear();
  size_t live() const { return live_; }

 private:
  struct Record {
    int scene_object = -1;
  };
  struct Slot {
    uint32_t generation = 1;
    bool alive = false;
    std::unique_ptr<Record> record;  // freed one frame after death
  };
  std::vector<Slot> slots_;
  std::vector<uint32_t> free_;
  std::vector<uint32_t> dying_[2];  // [0]: deleted this frame, [1]: deleted last frame
  size_t live_ = 0;
};

class ShadowCasterCache {
 public:
  enum class Refresh { kAlternation, kFirstFrame, kLevelChange, kCameraCut, kCascadesChanged };

  // Starts a frame: decides which cascades are culled this frame. `level` identifies the scene
  // (a new value is a level change); `cut_distance` in metres.
  void begin_frame(uint64_t level, const glm::vec3& camera_position, int cascades, bool alternate,
                   float cut_distance);
  bool cull_due(int cascade) const { return due_[cascade]; }
  Refresh reason() const { return reason_; }
  // A culled cascade's list (handles into table()).
  void store(int cascade, std::vector<ObjectHandle> list);
  // The cached list's scene objects whose handles still validate; `stale` counts the others.
  std::vector<int> cached(int cascade, int* stale = nullptr) const;
  void end_frame();
  ObjectTable& table() { return table_; }
  const ObjectTable& table() const { return table_; }
  // The table's handle of each scene object (rebuilt on a level change).
  const std::vector<ObjectHandle>& handles() const { return handles_; }
  void set_handles(std::vector<ObjectHandle> h) { handles_ = std::move(h); }
  uint64_t frame() const { return frame_; }
  uint64_t level() const { return level_; }

 private:
  ObjectTable table_;
  std::vector<ObjectHandle> handles_;
  std::vector<std::vector<ObjectHandle>> lists_;
  std::vector<bool> due_;
  std::vector<bool> have_;
  uint64_t level_ = 0, frame_ = 0;
  bool started_ = false;
  glm::vec3 last_camera_{0.0f};
  Refresh reason_ = Refresh::kFirstFrame;
};

}  // namespace twinlight::core
