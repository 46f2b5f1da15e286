// frame_plan.hpp: everything a backend needs to draw one frame, computed once on the CPU.
// Both backends take a FramePlan and nothing else that carries lighting; that is why their
// pictures agree (docs/architecture.md, "The one rule").
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/plan/batch_culling.hpp"
#include "core/plan/static_batches.hpp"
#include "core/shadows/drop_shadow.hpp"
#include "core/shadows/legacy_shadow_fit.hpp"
#include "core/base/draw_item.hpp"
#include "core/base/scene.hpp"
#include "core/sh/sh.hpp"
#include "core/shadows/shadow_plan.hpp"
#include "core/sh/sphere_lut.hpp"
#include "core/sh/sun_cube.hpp"
#include "core/ssao/ssao_plan.hpp"
#include "core/plan/vertex_blends.hpp"

namespace twinlight::core {

// Defaults are a working set-up (sokol-style): PlanSettings{} plans a 640x480 frame.
// Blending the light rig toward another over time (the talk's "blend in real time", and its
// switch between lighting types): the SH of the two are lerped, at no cost to either backend.
struct RigBlend {
  const RigDesc* target = nullptr;  // none: the scene's light rig alone
  float t = 0.0f;                   // 0: the scene's light rig, 1: the target
};

enum class PlanTarget { kBoth, kModern, kLegacy };

// How the modern path submits the meshes of its depth pre-pass, cascades and main pass:
// kMultiDraw, one glMultiDrawElementsIndirect a pass (a texture a call in the main pass) over
// per-draw data in a buffer; kPerDraw, a draw call and its uniforms for each object, to compare.
enum class Submission { kMultiDraw, kPerDraw };

// How the modern path leaves out main-view draws hidden behind the depth pre-pass: kQueries, the
// talk's occlusion query per draw (its box), read back before the main pass; kHiZ, a depth
// pyramid built from the pre-pass and a compute pass testing every box against it, which writes
// the main pass's indirect commands with nothing read back (multi-draw submission only); kOff,
// every draw the CPU culling keeps.
// kAuto: Hi-Z where the main view draws at least kAutoOcclusionDraws (the occlusion queries with
// kPerDraw, which Hi-Z cannot write), none below that. Measured on llvmpipe at 640x480: the
// pyramid costs 2-3 ms whatever is drawn; on builtin:default (9 draws) it hides nothing, on the
// 16-block town (465 draws) the frame was the same, on 100 blocks (2,884) 10-14 % faster.
enum class Occlusion { kAuto, kQueries, kHiZ, kOff };
inline constexpr int kAutoOcclusionDraws = 1000;

struct PlanSettings {
  int width = 640;
  int height = 480;
  int sphere_lut_size = 64;  // the legacy path's SH texture, texels a side
  int sun_cube_size = 32;    // the legacy path's per-pixel sun table, texels a cube face side
  RigBlend light_blend;
  bool volumes = true;  // false: plan as if the scene had no ambient volume
  SsaoMethod ssao = SsaoMethod::kOff;
  bool ssao_reference = false;  // also compute ao_reference (dense; for tests and the report)
  LegacyShadowSettings legacy_shadow;  // the legacy path's one sun map (core/shadows/legacy_shadow_fit)
  bool drop_shadow = true;             // false: plan as if the scene had no drop shadow
  ShadowSettings shadows;  // the sun's cascades (core/shadows/cascades.hpp); shadows.enabled switches
  // The main camera's culling: a draw outside the view frustum, or whose bounding sphere spans
  // fewer pixels than this, is left out of the main view's passes (it may still cast shadows).
  float main_contribution_px = 1.0f;
  // Modern path: after the depth pre-pass, each main draw's box (DrawItem::query_box_view) is
  // tested against its depth, and a draw found behind it is not drawn in the main pass. Hi-Z on
  // a view of many draws, by measurement (docs/performance.md); it needs kMultiDraw, and a backend
  // refuses it with kPerDraw. Under Hi-Z the pre-pass draws the occluders (DrawItem::occluder)
  // first, builds the pyramid from them and culls the rest of itself against it too. kAuto
  // chooses by the number of main draws (FramePlan::occlusion holds the choice).
  Occlusion occlusion = Occlusion::kAuto;
  Submission submission = Submission::kMultiDraw;  // modern path
  // Which backend the plan is for: what only the other one reads is not planned (the legacy
  // lookup tables, vertex blends and sun map; the modern cascades and SSAO). FramePlan::volumes is
  // planned for both: modern draws the proxies, and legacy reads whether it is empty (no volume:
  // no dark-rig table and no blend).
  PlanTarget target = PlanTarget::kBoth;
  // Legacy path: static objects merged per cell and material into one display list each
  // (core/plan/static_batches.hpp); enabled = false draws every object by its own list.
  StaticBatchSettings legacy_batches;
  // Legacy path: light the main pass in one pass where it can (FramePlan::lit_cube); false keeps
  // the colour pass and the sun's additive pass apart everywhere.
  bool legacy_one_pass = true;
};

// One ambient volume, ready for the modern volume pass.
struct PlannedVolume {
  int shape = 0;                     // 0 sphere, 1 box (core::Volume::Shape)
  glm::mat4 proxy_model_view{1.0f};  // the proxy mesh (unit ball / cube, scale_bias applied)
  glm::mat4 view_to_volume{1.0f};    // view space -> the volume's unit ball / cube
  float falloff_start = 0.0f;
};

// What main-camera culling removed this frame (every object lands in one bucket).
struct MainCulling {
  int drawn = 0, removed_frustum = 0, removed_contribution = 0;
  int occluders = 0;  // of the drawn, those that are DrawItem::occluder
};

struct FramePlan {
  int width = 0;
  int height = 0;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  glm::mat4 inverse_projection{1.0f};  // clip -> view: positions rebuilt from depth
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

  // Ambient volumes (core/sh/volume.hpp), planned for both targets. The modern path draws
  // `volumes` into a blend buffer; the legacy path tests `volumes.empty()` and takes
  // `vertex_blend[d]`, the blend at each vertex of draw d (empty: 0 there).
  std::vector<PlannedVolume> volumes;
  VertexBlends vertex_blend;

  // Screen-space obscurance (modern path only; core/ssao/ssao_plan.hpp).
  SsaoPlan ssao;

  // The sun's cascaded shadow maps and their caster lists (core/shadows/shadow_plan.hpp).
  ShadowPlan shadows;

  // The legacy path's one sun shadow map (core/shadows/legacy_shadow_fit.hpp), and the drop shadow's
  // box under the main character (core/shadows/drop_shadow.hpp; both backends).
  LegacyShadowPlan legacy_shadow;
  DropShadowPlan drop_shadow;
  // The legacy path's merged static draws this frame (core/plan/batch_culling.hpp); their members
  // are skipped in `draws` (own_list false).
  LegacyBatchPlan legacy_batches;

  // The legacy path's per-frame lookup textures (core/sh/sphere_lut.hpp) and fixed-point scales.
  // Light and dark tables of one kind share their encoding, so the combiner may interpolate them.
  SphereLut ambient_lut_aov;    // full-range encoding, for the ambient AOV
  SphereLut ambient_lut_color;  // clamp(exposure * ambient / 2): the combiner doubles it
  SphereLut dark_lut_aov;
  SphereLut dark_lut_color;
  float color_lut_gain = 0.5f;   // exposure / 2
  float direct_aov_gain = 1.0f;  // 1 / max channel of the sun radiance: keeps the AOV table <= 1
  // The per-pixel sun (core/sh/sun_cube.hpp): the colour table at exposure / sun_combiner_scale,
  // which the combiner multiplies back with the albedo, and the AOV table at direct_aov_gain.
  SunCube sun_cube_color;
  SunCube sun_cube_aov;
  int sun_combiner_scale = 1;
  // The legacy main pass lights in one pass where this cube has a size (bake_lit_cube): the
  // ambient and the shadowed sun through one combiner chain, one pass over the geometry where the
  // colour pass and the sun's additive pass took two. It takes the draws no volume reaches
  // (vertex_blend empty); a volume's per-vertex blend of two tables leaves the chain no register
  // for the cube, so those keep the two passes. Planned with sun_combiner_scale <= 2 (a brighter
  // sun could clip the cube); otherwise size 0 and two passes for every draw.
  LitCube lit_cube;
  bool legacy_one_pass() const { return lit_cube.table.size > 0; }

  std::vector<DrawItem> draws;
  MainCulling main_culling;
  Occlusion occlusion = Occlusion::kHiZ;  // PlanSettings::occlusion, kAuto resolved (modern path)
  Submission submission = Submission::kMultiDraw;  // PlanSettings::submission (modern path)
  PlanTarget target = PlanTarget::kBoth;  // a backend refuses a plan made for the other one
  const std::vector<Mesh>* meshes = nullptr;
  const std::vector<Texture>* textures = nullptr;  // sRGB RGBA8; changes with geometry_revision
  uint64_t geometry_revision = 0;
};

FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings);
// The same, carrying the shadow casters' alternation across frames (core/shadows/shadow_caster_cache.hpp).
FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings,
                     ShadowCasterCache* shadow_cache);
// The same, keeping also what the plan makes from the scene alone and the legacy lookup tables
// (core/plan/plan_cache.hpp): the same plan, in less time when little changed since last frame.
struct PlanCache;
FramePlan plan_frame(const Scene& scene, const Camera& camera, const PlanSettings& settings,
                     PlanCache* cache);

}  // namespace twinlight::core
