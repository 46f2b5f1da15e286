// frame_plan.hpp: everything a backend needs to draw one frame, computed once on the CPU.
// Both backends take a FramePlan and nothing else that carries lighting; that is why their
// pictures agree (DESIGN.md, "The one rule of the architecture").
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/scene.hpp"
#include "core/sh.hpp"
#include "core/sphere_lut.hpp"

namespace core {

// Defaults are a working set-up (sokol-style): PlanSettings{} plans a 640x480 frame.
struct PlanSettings {
  int width = 640;
  int height = 480;
  int sphere_lut_size = 64;  // the legacy path's SH texture, texels a side
};

struct DrawItem {
  int object = 0;
  int mesh = 0;
  glm::mat4 model{1.0f};
  glm::mat4 model_view{1.0f};
  glm::mat3 normal_view{1.0f};  // inverse transpose of model_view's 3x3
  glm::vec3 albedo{0.8f};
};

struct FramePlan {
  int width = 0;
  int height = 0;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  float near = 0.1f;
  float far = 200.0f;
  float exposure = 1.0f;

  // Ambient: the light rig (9) and the dark rig (4), re-projected into view space this frame.
  Sh9 light_sh_view{};
  Sh4 dark_sh_view{};
  Sh9 light_poly_view{};  // the same, as the polynomial a shader evaluates (sh_polynomial)
  Sh4 dark_poly_view{};

  // Sun: unit direction toward the light in view space, and its radiance I * c.
  glm::vec3 sun_dir_view{0.0f, 0.0f, 1.0f};
  glm::vec3 sun_radiance{0.0f};

  // The legacy path's per-frame lookup textures (core/sphere_lut.hpp) and fixed-point scales.
  SphereLut ambient_lut_aov;     // full-range encoding, for the ambient AOV
  SphereLut ambient_lut_color;   // clamp(exposure * ambient / 2): the combiner doubles it
  float color_lut_gain = 0.5f;   // exposure / 2
  float direct_aov_gain = 1.0f;  // 1 / max channel of the sun radiance: keeps vertex colour <= 1

  std::vector<DrawItem> draws;
  const std::vector<Mesh>* meshes = nullptr;
  uint64_t geometry_revision = 0;
};

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings);

}  // namespace core
