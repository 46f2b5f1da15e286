// batch_culling.hpp: which legacy batches (static_batches.hpp) a frame draws, culled as whole
// cells: the main view by its frustum and by contribution, the sun map's depth batches by its
// light-space box and by contribution.
// Contribution: a batch is left out when its largest member, put at the batch box's nearest point
// to the camera, would span fewer pixels than PlanSettings::main_contribution_px: then every
// member would have been culled on its own. A kept batch draws all its members, so a small object
// in it that per-object culling would remove is drawn (docs/performance.md, "Legacy batches").
#pragma once

#include <memory>
#include <vector>

#include "core/base/draw_item.hpp"
#include "core/plan/static_batches.hpp"
#include "core/shadows/legacy_shadow_fit.hpp"

namespace twinlight::core {

struct LegacyBatchPlan {
  std::shared_ptr<const StaticBatches> batches;  // null: batching is off, every object its own list
  // One per batch the main view draws, its state as a member's DrawItem would carry it: `mesh` is
  // the batch's index, `object` -1, `model` the identity (the geometry is in world space) and
  // `model_view` the view.
  std::vector<DrawItem> main;
  std::vector<int> sun_map;  // the depth batches the sun map draws (under the identity model)
  int main_removed_frustum = 0, main_removed_contribution = 0;
  int sun_map_removed_contribution = 0;  // in the map's box, but below BatchView::sun_min_px
  // Whether object i is drawn by its own list (FramePlan::draws) rather than by a batch.
  bool own_list(int object) const { return !batches || !batches->batched(object); }
};

struct BatchView {
  const Camera* camera = nullptr;
  glm::mat4 view{1.0f};
  glm::mat4 view_projection{1.0f};
  int height = 480;
  float min_px = 1.0f;  // PlanSettings::main_contribution_px
  // The sun map's contribution threshold, in pixels of this frame (0: none): the talk's first
  // cascade threshold (LegacyShadowSettings::contribution_px, kContributionLines-high pixels).
  float sun_min_px = 0.0f;
};

// The depth batches of `list` whose box meets the clip volume of `clip_from_world` (one tile of a
// shadow map, which the backend draws in framebuffer-sized pieces).
std::vector<int> depth_batches_in_clip(const StaticBatches& batches, const std::vector<int>& list,
                                       const glm::mat4& clip_from_world);

// `batches`: the scene's (cached_static_batches, or a PlanCache's StaticBatchCache).
LegacyBatchPlan plan_legacy_batches(const Scene& scene, std::shared_ptr<const StaticBatches> batches,
                                    const BatchView& view, const LegacyShadowPlan& sun);

}  // namespace twinlight::core
