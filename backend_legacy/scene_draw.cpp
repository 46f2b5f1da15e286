#include "backend_legacy/scene_draw.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace twinlight::legacy {

void begin_pass(Gl14Device& d, const core::FramePlan& plan, bool clear) {
  auto& gl = d.gl;
  gl.Viewport(0, 0, plan.width, plan.height);
  gl.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  if (clear) gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  gl.Enable(GL_NORMALIZE);  // glTF nodes may scale: normals are renormalised after the modelview
  gl.ShadeModel(GL_SMOOTH);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadMatrixf(glm::value_ptr(plan.projection));
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
}

void enable_sun(Gl14Device& d, const core::FramePlan& plan, float gain) {
  auto& gl = d.gl;
  const float zero[4] = {0, 0, 0, 1};
  const glm::vec3 diffuse = plan.sun_radiance * gain;
  const float diffuse4[4] = {diffuse.r, diffuse.g, diffuse.b, 1.0f};
  const float position[4] = {plan.sun_dir_view.x, plan.sun_dir_view.y, plan.sun_dir_view.z, 0.0f};
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();  // the light's position is given in eye space
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  gl.Lightfv(GL_LIGHT0, GL_AMBIENT, zero);
  gl.Lightfv(GL_LIGHT0, GL_SPECULAR, zero);
  gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, diffuse4);
  gl.Lightfv(GL_LIGHT0, GL_POSITION, position);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, zero);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_LIGHT0);
}

void disable_lighting(Gl14Device& d) {
  d.gl.Disable(GL_LIGHTING);
  d.gl.Disable(GL_LIGHT0);
}

bool in_set(const core::FramePlan& plan, size_t draw, DrawSet set) {
  if (set == DrawSet::kAll) return true;
  return plan.vertex_blend[draw].empty() == (set == DrawSet::kUnblended);
}

void for_each_main_draw(const core::FramePlan& plan,
                        const std::function<void(const core::DrawItem&, size_t)>& object,
                        const std::function<void(const core::DrawItem&)>& batch, DrawSet set) {
  const core::LegacyBatchPlan& lb = plan.legacy_batches;
  const bool batches = set != DrawSet::kBlended;  // no volume reaches a batch's members
  // lb.main is in batch order, and batches are in the order of their first members.
  size_t next = 0;
  auto batches_before = [&](size_t index) {
    for (; next < lb.main.size(); ++next) {
      const core::DrawItem& b = lb.main[next];
      if (size_t(lb.batches->batches[size_t(b.mesh)].objects.front()) > index) break;
      if (batches) batch(b);
    }
  };
  for (size_t i = 0; i < plan.draws.size(); ++i) {
    const core::DrawItem& item = plan.draws[i];
    if (!item.main_visible) continue;  // main-camera culling (core)
    if (!lb.own_list(item.object)) continue;
    batches_before(i);
    if (in_set(plan, i, set)) object(item, i);
  }
  batches_before(plan.draws.size());
}

void draw_all(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
              const std::function<void(const core::DrawItem&)>& per_draw, DrawSet set) {
  auto& gl = d.gl;
  gl.MatrixMode(GL_MODELVIEW);
  for_each_main_draw(
      plan,
      [&](const core::DrawItem& item, size_t) {
        per_draw(item);
        gl.LoadMatrixf(glm::value_ptr(item.model_view));
        lists.call(item.mesh);
      },
      [&](const core::DrawItem& batch) {
        per_draw(batch);
        gl.LoadMatrixf(glm::value_ptr(batch.model_view));
        lists.call_batch(batch.mesh);
      },
      set);
  gl.LoadIdentity();
}

}  // namespace twinlight::legacy
