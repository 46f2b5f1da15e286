// scene_watch.hpp: reloads a scene file when it changes on disk. Polled by the demo's frame loop
// (at most every `interval_s`): a changed modification time or size triggers core::load_scene. A
// file caught half-written fails to load; the error is kept for the panel and the old scene stays,
// and the next change is tried again. builtin:* specs are never watched.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/base/error.hpp"
#include "core/base/scene.hpp"

namespace twinlight::demo {

class SceneWatch {
 public:
  explicit SceneWatch(std::string spec, double interval_s = 0.25, bool allow_outside_files = false);
  bool watching() const { return watching_; }
  // A newly loaded scene when the file changed since the last poll (and loaded), else nothing.
  std::optional<core::Scene> poll(double now_s);
  const std::string& last_error() const { return error_; }
  int reloads() const { return reloads_; }

 private:
  bool stamp(std::filesystem::file_time_type* t, uintmax_t* size) const;

  std::string spec_;
  double interval_s_;
  bool allow_outside_files_;
  bool watching_ = false;
  double last_poll_s_ = -1e9;
  std::filesystem::file_time_type time_{};
  uintmax_t size_ = 0;
  std::string error_;
  int reloads_ = 0;
};

}  // namespace twinlight::demo
