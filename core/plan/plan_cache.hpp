// plan_cache.hpp: what plan_frame keeps from one frame to the next, for a caller that plans the
// same scene frame after frame (a running game, `twinlight bench`). Each part is checked against
// the scene and settings of the frame, so a plan made with the cache equals, field by field, the
// plan made without it (tests/core/plan_cache_test.cpp), whatever changed in between.
#pragma once

#include "core/base/object_bounds_cache.hpp"
#include "core/plan/static_batch_cache.hpp"
#include "core/sh/lookup_table_cache.hpp"
#include "core/shadows/legacy_scene_box_cache.hpp"
#include "core/shadows/shadow_caster_cache.hpp"

namespace twinlight::core {

struct PlanCache {
  ShadowCasterCache shadows;            // the cascades' alternation (its lists are the plan's)
  ObjectBoundsCache bounds;             // the objects' world bounds
  LegacySceneBoxCache legacy_scene_box;  // the legacy map's light-space box of the scene
  LookupTableCache tables;              // the legacy sphere tables and sun cubes
  StaticBatchCache batches;             // the legacy batches, while the objects stay the same
};

}  // namespace twinlight::core
