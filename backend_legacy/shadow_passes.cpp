#include "backend_legacy/shadow_passes.hpp"

#include <algorithm>

#include "backend_legacy/combiners.hpp"
#include "backend_legacy/overlay.hpp"
#include "backend_legacy/pcf_taps.hpp"
#include "backend_legacy/scene_draw.hpp"

namespace twinlight::legacy {
void drop_shadow_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                      const ShadowMaps& maps, float strength) {
  const core::DropShadowPlan& p = plan.drop_shadow;
  if (!p.enabled || p.receivers.empty()) return;
  auto& gl = d.gl;
  begin_overlay(d, GL_ZERO, GL_SRC_COLOR);
  disable_lighting(d);
  const float r_bias = p.depth_bias / std::max(p.box.top_y - p.box.bottom_y, 1e-6f);
  bind_shadow_lookup(d, 0, maps.drop(), p.texgen_planes, r_bias);
  // a0 x a2 + a1 x (1 - a2): the compare where a2 = strength, white elsewhere.
  const float white_strength[4] = {1.0f, 1.0f, 1.0f, strength};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, white_strength);
  interpolate_from_texture(d, GL_CONSTANT, GL_CONSTANT, GL_SRC_ALPHA);
  // The box's thickness as two eye-space clip planes (identity modelview when given).
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  const double bottom[4] = {p.clip_bottom_view.x, p.clip_bottom_view.y, p.clip_bottom_view.z,
                            p.clip_bottom_view.w};
  const double top[4] = {p.clip_top_view.x, p.clip_top_view.y, p.clip_top_view.z,
                         p.clip_top_view.w};
  gl.ClipPlane(GL_CLIP_PLANE0, bottom);
  gl.ClipPlane(GL_CLIP_PLANE1, top);
  gl.Enable(GL_CLIP_PLANE0);
  gl.Enable(GL_CLIP_PLANE1);
  gl.Color4f(1, 1, 1, 1);
  // Only where the box can darken: elsewhere the lookup reads lit and the blend keeps the pixel.
  const glm::ivec4 r = p.screen_rect;
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(r.x, r.y, r.z - r.x, r.w - r.y);
  for (const core::DrawItem& item : plan.draws) {
    if (!item.main_visible) continue;
    if (!std::binary_search(p.receivers.begin(), p.receivers.end(), item.object)) continue;
    gl.LoadMatrixf(&item.model_view[0][0]);
    lists.call(item.mesh);
  }
  gl.Disable(GL_SCISSOR_TEST);
  gl.LoadIdentity();
  gl.Disable(GL_CLIP_PLANE0);
  gl.Disable(GL_CLIP_PLANE1);
  unbind_shadow_lookup(d, 0);
  end_overlay(d);
}

void sun_shadow_aov_pass(Gl14Device& d, const core::FramePlan& plan, const DisplayLists& lists,
                         const ShadowMaps& maps, const LookupTextures& tex) {
  auto& gl = d.gl;
  begin_pass(d, plan);
  // A diffuse of ~1e4 saturates the lit colour to 1 wherever n.l > 1e-4: a step of n.l.
  const glm::vec3 c = plan.sun_radiance;
  enable_sun(d, plan, 1e4f / std::max(std::min({c.r, c.g, c.b}), 1e-4f));
  const float white[4] = {1, 1, 1, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  const int taps = bind_pcf_taps(d, plan, maps);  // their mean, then x the step
  if (taps > 0) {
    bind_unit(d, taps, tex.white(), false);
    combine(d, GL_MODULATE, GL_PREVIOUS, GL_PRIMARY_COLOR, 1.0f);
  }
  draw_all(d, plan, lists, [](const core::DrawItem&) {});
  if (taps > 0) reset_unit(d, taps);
  unbind_pcf_taps(d, taps);
  disable_lighting(d);
}

core::Aov decode_shadow(const std::vector<uint8_t>& rgba, const std::vector<float>& depth) {
  // Background reads 1 (nothing there to shadow), as on modern and in shadow_reference.
  core::Aov aov{1, std::vector<float>(depth.size(), 1.0f)};
  for (size_t p = 0; p < depth.size(); ++p) {
    if (depth[p] < 1.0f) aov.data[p] = rgba[4 * p] / 255.0f;
  }
  return aov;
}

}  // namespace twinlight::legacy
