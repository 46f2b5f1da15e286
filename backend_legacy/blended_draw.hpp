// blended_draw.hpp: the draw walk of passes that carry the volume blend per vertex. A draw whose
// vertices a volume reaches (plan.vertex_blend[d] not empty) is drawn from client arrays with a
// per-vertex colour built by `color`; the others replay their display list under one glColor.
// With GL_COLOR_MATERIAL on GL_DIFFUSE, that colour is also the lit material, so its alpha (the
// blend) survives lighting into the primary colour, where the combiner reads it. Batches replay
// their lists under one glColor each (no volume reaches their members), in object order
// (for_each_main_draw, scene_draw.hpp).
#pragma once

#include <functional>
#include <vector>

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/scene_draw.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// RGBA of a vertex from its draw and its blend.
using VertexColor = std::function<glm::vec4(const core::DrawItem&, float blend)>;

void draw_blended(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                  const VertexColor& color,
                  const std::function<void(const core::DrawItem&)>& per_draw,
                  DrawSet set = DrawSet::kAll);

}  // namespace twinlight::legacy
