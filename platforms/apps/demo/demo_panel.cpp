// demo_panel.cpp: the ImGui panel (demo_panel.hpp).
#include "platforms/apps/demo/demo_panel.hpp"

#include <imgui.h>

#include <cstdio>

#include "core/sh/rig_presets.hpp"

namespace twinlight::demo {
namespace {

void rig_editor(DemoState& state, RigSide side) {
  for (int a = 0; a < 6; ++a) {
    AxisEdit e = state.axis(side, a);
    ImGui::PushID(a + (side == RigSide::kDark ? 100 : 0));
    bool changed = ImGui::ColorEdit3("##color", &e.color.x, ImGuiColorEditFlags_NoInputs);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    changed |= ImGui::DragFloat(axis_names()[a], &e.intensity, 0.01f, -4.0f, 4.0f, "%.3f");
    if (changed) state.set_axis(side, a, e);
    ImGui::PopID();
  }
}

}  // namespace

PanelActions draw_panel(DemoState& state, const PanelInfo& info, double now_s) {
  PanelActions act;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(262, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("twinlight demo");
  ImGui::Text("%s  %dx%d", info.backend.c_str(), info.width, info.height);
  ImGui::SameLine();
  if (ImGui::SmallButton("switch (Tab)")) act.switch_backend = true;
  ImGui::TextWrapped("%s", info.reason.c_str());
  ImGui::Text("frame %.1f ms (%.0f fps)", info.frame_ms,
              info.frame_ms > 0 ? 1000.0 / info.frame_ms : 0.0);
  ImGui::Text("render %.1f ms, plan %.2f ms", info.render_ms, info.plan_ms);

  ImGui::Separator();
  ImGui::Text("rig: %s", state.rig_name().c_str());
  for (int i = 0; i < kRigCount; ++i) {
    char label[48];
    std::snprintf(label, sizeof label, "%d %s", i + 1, core::rig_presets()[i].name.c_str());
    if (i % 2) ImGui::SameLine(130);
    if (ImGui::RadioButton(label, state.rig_index() == i)) state.select_rig(i, now_s);
  }
  if (state.blending()) ImGui::ProgressBar(state.blend_t(), ImVec2(-1, 0), "blending");

  ImGui::Separator();
  for (const Toggle& t : state.toggles()) {
    bool on = t.on;
    const std::string label = t.note.empty() ? t.name : t.name + " (" + t.note + ")";
    if (ImGui::Checkbox(label.c_str(), &on)) state.set_toggle(t.name, on);
  }

  if (ImGui::CollapsingHeader("light rig (axis colour, intensity)", ImGuiTreeNodeFlags_DefaultOpen))
    rig_editor(state, RigSide::kLight);
  if (ImGui::CollapsingHeader("dark rig (axis colour, intensity)"))
    rig_editor(state, RigSide::kDark);

  ImGui::Separator();
  ImGui::TextWrapped("scene %s%s (reloads: %d)", info.scene.c_str(),
                     info.watching ? ", watched" : "", info.reloads);
  if (!info.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", info.error.c_str());
  ImGui::TextDisabled("WASD QE fly, arrows/right drag look");
  ImGui::TextDisabled("Tab backend, 1-4 rigs, H panel");
  ImGui::TextDisabled("V volumes, O ssao, X shadows");
  ImGui::End();
  return act;
}

}  // namespace twinlight::demo
