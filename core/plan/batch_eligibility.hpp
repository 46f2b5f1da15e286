// batch_eligibility.hpp: which objects keep their own display list on the legacy path. A batch
// replays one list under one set of per-draw state, so a member may carry no state beyond its
// material's (albedo, base-colour texture); everything here carries some, per object.
#pragma once

#include <vector>

#include "core/base/scene.hpp"

namespace twinlight::core {

enum class OwnList : uint8_t {
  kNo,                  // may be merged
  kDropShadowCaster,    // the hero: drawn alone into the drop map
  kDropShadowReceiver,  // redrawn alone by the drop pass (LEQUAL): its depth must be its own
  kShadowCookie,        // its depth is pinned to the map's near plane (glDepthRange per draw)
  kAmbientVolume,       // a volume proxy meets it: per-vertex blend colours (FramePlan::vertex_blend)
};

// Per object, whether and why it keeps its own list. The volume test is plan_vertex_blend's (a
// draw gets a blend exactly where its world box meets a proxy's), and the drop shadow's receivers
// are plan_drop_shadow's, so no merged object ever needs either.
std::vector<OwnList> own_list_reasons(const Scene& scene);

}  // namespace twinlight::core
