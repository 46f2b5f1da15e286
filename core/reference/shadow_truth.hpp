// shadow_truth.hpp: the ground truth that shadow maps are measured against (docs/shadows.md "Ground
// truth", AOV shadow_reference). Per pixel, a primary ray from the camera through the pixel's
// centre (as the rasteriser samples it) finds the visible surface; a second ray from there toward
// the sun says whether it is lit (1) or shadowed (0). A surface facing away from the sun is 0.
// Both rays use the Embree scene of core/reference/ao_truth.hpp (SceneRaycaster), on the CPU.
#pragma once

#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

struct ShadowReference {
  Aov visibility;  // 1 lit, 0 shadowed; background pixels hold 1 (the sky is lit)
  Aov depth;       // linear view depth of the primary hit; 0 marks a background pixel
};

// Rays toward `scene.sun.from`, for the camera and size of `plan`.
ShadowReference shadow_reference(const Scene& scene, const FramePlan& plan);

// Two shadow images compared as docs/shadows.md states it: both thresholded at 0.5, over the
// pixels both cover (depth > 0 in both depth images) that lie more than `band_px` pixels
// (Chebyshev) from a shadow edge of either image (a covered neighbour on the other side of 0.5).
struct ShadowAgreement {
  size_t pixels = 0;  // compared
  size_t agree = 0;
  size_t near_edge = 0;   // covered, left out
  size_t shadowed_b = 0;  // compared pixels that `b` has in shadow (the figure is not all lit)
  double share() const { return pixels ? double(agree) / double(pixels) : 0.0; }
};
ShadowAgreement shadow_agreement(const Aov& a, const Aov& depth_a, const Aov& b, const Aov& depth_b,
                                 int width, int height, int band_px = 3);

}  // namespace twinlight::core
