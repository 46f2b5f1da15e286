// demo_panel.hpp: the Dear ImGui panel. It shows the backend and the frame time, and edits the
// DemoState through the same methods the script calls: rig presets, technique toggles, the light
// and dark rigs' axis colours and signed intensities. Built before the frame is planned, so an
// edit shows in the same frame.
#pragma once

#include <string>

#include "platforms/apps/demo/demo_state.hpp"

namespace twinlight::demo {

struct PanelInfo {
  std::string backend;     // "modern" / "legacy"
  std::string reason;      // context and why
  double frame_ms = 0.0;   // whole frame, loop to loop (smoothed)
  double render_ms = 0.0;  // the backend's render + readback (smoothed)
  double plan_ms = 0.0;
  int width = 0, height = 0;
  std::string scene;
  bool watching = false;
  int reloads = 0;
  std::string error;  // last reload or render error
};

struct PanelActions {
  bool switch_backend = false;
};

PanelActions draw_panel(DemoState& state, const PanelInfo& info, double now_s);

}  // namespace twinlight::demo
