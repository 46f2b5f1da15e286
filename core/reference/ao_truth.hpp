// ao_truth.hpp: the scene's true volumetric obscurance, the ground truth SSAO is measured against
// (docs/ssao.md, ao_truth). For each pixel's surface point (from a linear-depth AOV), the
// share of the ball of radius R around it that lies inside geometry: N low-discrepancy points in
// the ball (a Halton sequence turned per pixel), each tested for insideness by its winding number,
// from the signed crossings of rays cast with Embree. It is counted per object (one Embree
// geometry each) over every crossing, coincident faces included (a wall's top under its roof, a
// box standing on another); a point inside any object is inside, so objects and the merged parts
// of one mesh may overlap. When every mesh is closed one ray gives the exact winding number; an
// open mesh (JapaneseTemple) bounds no volume, and its generalised winding number is taken as the
// mean over 16 directions. It knows what a depth buffer cannot: what lies behind a foreground
// object.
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
  // Inside some object: its winding number at p is at least one half in magnitude.
  bool inside(const glm::vec3& p) const;
  // The same from the signed crossings of one ray from p along `dir` (unit). For closed meshes
  // every direction agrees, which makes it a ground truth; an open mesh's answer depends on it.
  bool inside_along(const glm::vec3& p, const glm::vec3& dir) const;
  // Every mesh's edges cancel (each a -> b matched by b -> a): it bounds a volume.
  bool closed() const;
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
