#include "core/base/scene.hpp"

#include <atomic>

namespace twinlight::core {

uint64_t next_geometry_revision() {
  static std::atomic<uint64_t> scenes{1};
  return scenes.fetch_add(1) << 32;
}

int Scene::find_object(const std::string& name) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const Object& o : objects) n += meshes[o.mesh].indices.size() / 3;
  return n;
}

}  // namespace twinlight::core
