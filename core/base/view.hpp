// view.hpp: the camera as glTF defines it (right-handed, looks down -Z, vertical fov) turned into
// the view and projection matrices both backends use, and linear view depth.
#pragma once

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

glm::mat4 view_matrix(const Camera& camera);
// OpenGL clip conventions: z in [-1, 1] after the divide.
glm::mat4 projection_matrix(const Camera& camera, float aspect);
// Linear view depth (metres along -Z) from a window-space depth d in [0, 1].
float linear_depth_from_window(float d, float near, float far);

}  // namespace twinlight::core
