// scene_draw.hpp: state every fixed-function pass shares: the plan's projection, depth test,
// back-face culling, the sun as GL_LIGHT0 (set in eye space), and the walk over the draw list.
#pragma once

#include <functional>

#include "backend_legacy/display_lists.hpp"
#include "backend_legacy/gl14_device.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::legacy {

// The pass state; `clear` false keeps what an earlier pass of the frame drew (the colour pass
// after the one-pass lit chain, over the draws it left).
void begin_pass(Gl14Device& d, const core::FramePlan& plan, bool clear = true);
// Which of the main view's draws a walk takes: all, those no volume reaches (every batch, and the
// objects whose plan.vertex_blend is empty), or the others.
enum class DrawSet { kAll, kUnblended, kBlended };
bool in_set(const core::FramePlan& plan, size_t draw, DrawSet set);
// GL_LIGHT0 from the plan's view-space sun with diffuse = sun radiance * gain; no ambient, no
// specular, and a zero light-model ambient, so the vertex colour is material * gain * I c n.l.
void enable_sun(Gl14Device& d, const core::FramePlan& plan, float gain);
void disable_lighting(Gl14Device& d);
// The main view's draws in object order: every object that keeps its own list and is
// main_visible, as `object(item, index in plan.draws)`, and every batch the plan kept
// (plan.legacy_batches.main) as `batch(item)`, where its first member would be drawn.
void for_each_main_draw(const core::FramePlan& plan,
                        const std::function<void(const core::DrawItem&, size_t)>& object,
                        const std::function<void(const core::DrawItem&)>& batch,
                        DrawSet set = DrawSet::kAll);
// Calls `per_draw` (material, texture-env colour...) then the draw's display list, for each of
// for_each_main_draw's draws (a batch under the view).
void draw_all(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const std::function<void(const core::DrawItem&)>& per_draw,
              DrawSet set = DrawSet::kAll);

}  // namespace twinlight::legacy
