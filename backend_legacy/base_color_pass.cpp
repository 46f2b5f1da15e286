#include "backend_legacy/base_color_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_legacy/overlay.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {

void base_color_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                     const BaseColorTextures& base) {
  auto textured = [&](const core::DrawItem& item) {
    return item.main_visible && item.texture >= 0 && size_t(item.texture) < base.size();
  };
  auto own = [&](const core::DrawItem& item) {
    return textured(item) && plan.legacy_batches.own_list(item.object);
  };
  bool any = false;
  for (const core::DrawItem& item : plan.draws) any = any || own(item);
  for (const core::DrawItem& batch : plan.legacy_batches.main) any = any || textured(batch);
  if (!any) return;
  auto& gl = d.gl;
  begin_overlay(d, GL_ZERO, GL_SRC_COLOR);
  disable_lighting(d);
  gl.ActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
  gl.Enable(GL_TEXTURE_2D);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.MatrixMode(GL_MODELVIEW);
  for (const core::DrawItem& item : plan.draws) {
    if (!own(item)) continue;
    gl.BindTexture(GL_TEXTURE_2D, base.at(item.texture));
    gl.LoadMatrixf(glm::value_ptr(item.model_view));
    lists.call(item.mesh);
  }
  for (const core::DrawItem& batch : plan.legacy_batches.main) {
    if (!textured(batch)) continue;
    gl.BindTexture(GL_TEXTURE_2D, base.at(batch.texture));
    gl.LoadMatrixf(glm::value_ptr(batch.model_view));
    lists.call_batch(batch.mesh);
  }
  gl.LoadIdentity();
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.Disable(GL_TEXTURE_2D);
  gl.ActiveTexture(GL_TEXTURE0);
  end_overlay(d);
}

}  // namespace twinlight::legacy
