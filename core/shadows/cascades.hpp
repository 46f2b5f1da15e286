// cascades.hpp: the sun's cascaded shadow maps, fitted in core (docs/architecture.md, "The one rule").
// Splits: the practical scheme, a lerp by `split_lambda` between the logarithmic split (even
// texel density over depth, lambda 1) and the uniform split (lambda 0); 0.75 leans logarithmic
// as most engines do, so the first cascade stays a few metres deep.
// Stability: each cascade covers the bounding sphere of its slice of the view frustum. The
// sphere's radius depends only on the camera's fov, aspect and the split depths, never on where
// the camera looks, so the ortho projection keeps its size as the camera turns; its centre is
// snapped to whole texels in a light space that depends on the sun alone, so a moving camera
// shifts the map by whole texels and shadows do not swim.
// Pancaking: the light's near plane is pulled in to the sphere (depth range = its diameter,
// best precision); casters between the sun and that plane are flattened onto it by depth clamp
// (GL_DEPTH_CLAMP in the modern pass), so they still cast. `Pancake::kVertex` clamps each
// vertex instead, as the talk's consoles did: a triangle reaching far toward the sun then has its
// depth bent back along its whole face, and light leaks through it behind the near plane (the
// talk's sliver). The shadow cookie (scene file `shadow_cookie`) removes it for the objects it
// names: their every vertex is baked to the near plane, so they occlude everything behind them in
// light space, their own surfaces included: they lose their self-shadowing, so the talk keeps the
// cookie for walls and other large occluders.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"
#include "core/shadows/pcf_pattern.hpp"

namespace twinlight::core {

inline constexpr int kMaxCascades = 8;
// The frame height the talk's contribution thresholds were set at: Toy Story 3 drew 720 lines.
inline constexpr float kContributionLines = 720.0f;

// Zero in `cascades` or `resolution` means "the scene's" (settings.shadows in the scene file;
// 3 and 512 when it says nothing): resolve_shadow_settings fills them in.
struct ShadowSettings {
  bool enabled = true;
  int cascades = 0;
  int resolution = 0;
  Pancake pancake = Pancake::kUnset;  // unset: the scene's, then depth clamp
  float split_lambda = 0.75f;         // practical split: 1 logarithmic, 0 uniform
  // The view depths the cascades cover: from the nearest object the main view keeps (or the
  // camera's near; core/shadows/shadow_plan.cpp cascade_depth_range) to `max_distance` metres or the
  // camera's far. 0: the scene's (settings.shadows.max_distance; builtin:town's reaches its far
  // corner), else 80 m.
  float max_distance = 0.0f;
  // Contribution culling, the talk's: a caster whose bounding sphere's diameter covers fewer
  // pixels of the main camera's view than this is skipped by the cascade; cascade 4.. use the
  // last value. The pixels are those of a kContributionLines-high frame, the game's, whatever
  // the frame's own size. (The main view's own threshold, 1 px of the frame itself, is
  // PlanSettings::main_contribution_px.)
  std::array<float, 3> contribution_px = {5.0f, 15.0f, 25.0f};
  // Depth bias, in texels of the cascade's world size turned into its depth units: the dynamic
  // (receiver-plane) bias is clamped to [bias_min, bias_max]; where a pixel quad straddles two
  // cascades the derivatives mean nothing, and `static_bias` is used instead.
  float bias_min_texels = 0.35f;
  float bias_max_texels = 6.0f;
  float static_bias_texels = 6.0f;
  // The mask's filter (core/shadows/pcf_pattern.hpp) and the grid's Gaussian, in texels, which
  // the rotated pattern's spread follows (core::ShadowPlan::pcf_weights, pcf_taps).
  ShadowFilter filter = ShadowFilter::kRotated;
  float pcf_sigma_texels = 0.75f;
  // The talk's alternation: cascade 1 culled every frame, cascades 2 and 3 on alternate frames
  // (core/shadows/shadow_caster_cache.hpp). A list culled one frame is reused the next, so it is culled
  // with the region grown by `alternation_margin` metres.
  bool alternate = true;
  float alternation_margin = 0.5f;
  float camera_cut_distance = 4.0f;  // metres: a camera jump beyond this refreshes every cascade
  // Casters that bound solids (core/base/closed_mesh.hpp) are drawn by their front faces alone:
  // the same depth for half the triangles (ShadowCascadePlan::front_faces_only). false: every
  // caster by both faces, the frame to compare with.
  bool solids_by_front_faces = true;
};

// Fills in the zeros from the scene's settings (then 3 cascades, 512 texels) and clamps.
ShadowSettings resolve_shadow_settings(const ShadowSettings& s, const RenderSettings& scene);

// View-space split depths (metres along -Z): N + 1 values from near to far.
std::vector<float> practical_splits(float near, float far, int cascades, float lambda);

// A light space that depends on the sun alone: rows are the basis, -Z points along the light.
glm::mat3 light_rotation(const glm::vec3& sun_from);

struct CascadeFit {
  glm::mat4 view_projection{1.0f};  // world -> the cascade's clip space (ortho, GL z in [-1, 1])
  glm::vec3 center_light{0.0f};     // snapped sphere centre in light space
  float radius = 0.0f;              // world metres
  float texel_world = 0.0f;         // one texel's side in metres (2 radius / resolution)
  float depth_range = 0.0f;         // metres from the pancaked near plane to the far plane
  float near_split = 0.0f, far_split = 0.0f;  // view depths of the slice
};

// The bounding sphere of the view-frustum slice [near_split, far_split] (view space: centre on
// the -Z axis): returns (centre depth along -Z, radius).
glm::vec2 slice_sphere(float fov_y_rad, float aspect, float near_split, float far_split);

// One cascade, fitted stably (snapped) and pancaked.
CascadeFit fit_cascade(const Camera& camera, float aspect, const glm::vec3& sun_from,
                       float near_split, float far_split, int resolution);

}  // namespace twinlight::core
