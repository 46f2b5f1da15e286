// ao_truth.hpp: the scene's true volumetric obscurance, the ground truth SSAO is measured against
// (docs/ssao.md, ao_truth). For each pixel's surface point (from a linear-depth AOV), the
// share of the ball of radius R around it that lies inside closed geometry: N low-discrepancy
// points in the ball (a Halton sequence turned per pixel), each tested for insideness by ray
// parity with Embree. Parity is counted per object (one Embree geometry each) over every crossing
// of the ray, coincident faces included (a wall's top under its roof, a box standing on another);
// a point inside any object is inside, so objects may overlap; parts merged into one mesh that overlap each other
// would read outside in their overlap (builtin:default's room corners and the Hero's neck, a few
// cm^3). It knows what a depth buffer cannot: what lies behind a foreground object.
#pragma once

#include <memory>

#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

class SceneRaycaster {
 public:
  explicit SceneRaycaster(const Scene& scene);
  ~SceneRaycaster();
  SceneRaycaster(const SceneRaycaster&) = delete;
  SceneRaycaster& operator=(const SceneRaycaster&) = delete;
  bool inside(const glm::vec3& p) const;
  // Parity along the ray from p in `dir` (unit). For closed meshes every direction agrees, which
  // makes the parity a ground truth; an open mesh's answer depends on the direction.
  bool inside_along(const glm::vec3& p, const glm::vec3& dir) const;
  // The nearest hit along org + t dir, t in (tnear, tfar): t, the object index (objects are
  // Embree geometries in Scene::objects order) and the unit geometric normal (world), or
  // object = -1 when nothing is hit. Shared by shadow_reference and the drop shadow's ground.
  struct Hit {
    float t = 0.0f;
    int object = -1;
    glm::vec3 normal{0.0f};
  };
  Hit cast(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) const;
  bool occluded(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ao_truth for every pixel of `depth` (linear view depth, 0 = background -> 0.5, as ao there).
Aov ao_truth(const Scene& scene, const FramePlan& plan, const Aov& depth, float radius,
             int samples = 256);

}  // namespace twinlight::core
