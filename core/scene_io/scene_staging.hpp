// scene_staging.hpp: what a scene file may do to a model made elsewhere so that it can be lit and
// measured: place it (`transform`: scale, then rotation about world X, Y, Z, then translation,
// applied to every object and glTF camera) and stand it on a floor (`floor`: a closed slab, so that
// the ray-cast references see solid ground). A model that needs either says so in its scene file,
// never in code (README, "Scene-file keys").
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

struct ModelTransform {
  float scale = 1.0f;
  glm::vec3 rotation_deg{0.0f};  // about world X, then Y, then Z
  glm::vec3 translate{0.0f};
  glm::mat4 matrix() const;
};

struct FloorDesc {
  float y = 0.0f;                        // height of its top face
  glm::vec2 center{0.0f};                // x, z
  float size = 10.0f;                    // side of the square, metres
  float thickness = 0.2f;                // the slab goes down from y
  glm::vec3 color{0.55f, 0.55f, 0.55f};  // linear albedo
};

void transform_scene(Scene& scene, const ModelTransform& t);
void add_floor(Scene& scene, const FloorDesc& floor);  // an object named "Floor"

}  // namespace twinlight::core
