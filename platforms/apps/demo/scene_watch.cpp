// scene_watch.cpp: the scene file's change detection and reload (scene_watch.hpp).
#include "platforms/apps/demo/scene_watch.hpp"

#include "core/scene_io/scene_loader.hpp"

namespace twinlight::demo {

SceneWatch::SceneWatch(std::string spec, double interval_s, bool allow_outside_files)
    : spec_(std::move(spec)), interval_s_(interval_s), allow_outside_files_(allow_outside_files) {
  watching_ = spec_.rfind("builtin:", 0) != 0 && stamp(&time_, &size_);
}

bool SceneWatch::stamp(std::filesystem::file_time_type* t, uintmax_t* size) const {
  std::error_code ec;
  *t = std::filesystem::last_write_time(spec_, ec);
  if (ec) return false;
  *size = std::filesystem::file_size(spec_, ec);
  return !ec;
}

std::optional<core::Scene> SceneWatch::poll(double now_s) {
  if (!watching_ || now_s - last_poll_s_ < interval_s_) return std::nullopt;
  last_poll_s_ = now_s;
  std::filesystem::file_time_type t;
  uintmax_t size = 0;
  if (!stamp(&t, &size) || (t == time_ && size == size_)) return std::nullopt;
  time_ = t;
  size_ = size;
  auto scene = core::load_scene(spec_, core::LoadOptions{allow_outside_files_});
  if (!scene) {
    error_ = scene.error().message;
    return std::nullopt;
  }
  error_.clear();
  ++reloads_;
  return std::move(*scene);
}

}  // namespace twinlight::demo
