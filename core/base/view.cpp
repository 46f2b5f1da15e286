#include "core/base/view.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace twinlight::core {

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.target, camera.up);
}

glm::mat4 projection_matrix(const Camera& camera, float aspect) {
  return glm::perspective(glm::radians(camera.fov_y_deg), aspect, camera.near, camera.far);
}

float linear_depth_from_window(float d, float near, float far) {
  const float ndc = 2.0f * d - 1.0f;
  return 2.0f * near * far / (far + near - ndc * (far - near));
}

}  // namespace twinlight::core
