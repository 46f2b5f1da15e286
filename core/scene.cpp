#include "core/scene.hpp"

namespace core {

Bounds transform_bounds(const Bounds& local, const glm::mat4& m) {
  // Arvo: the world box of a transformed box from the matrix's absolute values.
  const glm::vec3 c = glm::vec3(m * glm::vec4(local.center(), 1.0f));
  const glm::vec3 e = 0.5f * (local.max - local.min);
  glm::vec3 w(0.0f);
  for (int i = 0; i < 3; ++i) w += glm::abs(glm::vec3(m[i])) * e[i];
  return {c - w, c + w};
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

}  // namespace core
