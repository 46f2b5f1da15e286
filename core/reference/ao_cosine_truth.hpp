// ao_cosine_truth.hpp: the reference for the horizon rival (--ssao horizon, core/ssao/ssao_plan.hpp),
// which estimates cosine-weighted visibility within the sphere's radius, not volume, so ao_truth
// does not measure it. For each pixel: the camera ray's hit on the scene (Embree, the same
// SceneRaycaster as ao_truth) and its geometric normal facing the camera; N cosine-weighted
// directions about that normal (Halton 2, 3, turned per pixel); the share v of those rays that
// leave the surface without a hit within R. Reported on the horizon pass's scale, ao = 1 - v / 2
// (a plane 0.5, fully enclosed 1). Pixels whose camera ray misses keep 0.5.
#pragma once

#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

// The cosine-weighted reference for every pixel that `depth` covers (linear view depth, 0 =
// background).
Aov ao_cosine_truth(const Scene& scene, const FramePlan& plan, const Aov& depth, float radius,
                    int samples = 128);

}  // namespace twinlight::core
