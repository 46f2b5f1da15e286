#include "core/scene_io/scene_staging.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"

namespace twinlight::core {

glm::mat4 ModelTransform::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotation_deg.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotation_deg.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotation_deg.x), glm::vec3(1, 0, 0));
  return glm::scale(m, glm::vec3(scale));
}

void transform_scene(Scene& scene, const ModelTransform& t) {
  const glm::mat4 m = t.matrix();
  for (Object& o : scene.objects) o.world = m * o.world;
  auto place = [&](Camera& c) {
    c.position = glm::vec3(m * glm::vec4(c.position, 1.0f));
    c.target = glm::vec3(m * glm::vec4(c.target, 1.0f));
    c.up = glm::normalize(glm::mat3(m) * c.up);
    c.near *= t.scale;
    c.far *= t.scale;
  };
  place(scene.camera);
  for (auto& [name, camera] : scene.cameras) place(camera);
}

void add_floor(Scene& scene, const FloorDesc& f) {
  scene.materials.push_back({"Floor", f.color});
  Mesh mesh = make_box({f.size, f.thickness, f.size});
  mesh.name = "Floor";
  scene.meshes.push_back(std::move(mesh));
  const glm::mat4 world =
      glm::translate(glm::mat4(1.0f), glm::vec3(f.center.x, f.y - 0.5f * f.thickness, f.center.y));
  scene.objects.push_back(
      {"Floor", int(scene.meshes.size() - 1), int(scene.materials.size() - 1), world});
}

}  // namespace twinlight::core
