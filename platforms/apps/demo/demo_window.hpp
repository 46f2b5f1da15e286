// demo_window.hpp: `twinlight demo`: a GLFW window (X11) showing the scene lit by one of the two
// backends. The backend renders headless, exactly as `twinlight render` does (modern on EGL,
// legacy on OSMesa), on a thread of its own (render_worker.hpp); the colour it reads back is
// uploaded as a texture and drawn by the window's own GL context, under the ImGui panel. Tab
// switches backends at run time: each is opened the first time it is asked for and kept alive.
#pragma once

#include <string>

#include "core/base/error.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::demo {

struct WindowDesc {
  std::string scene = "builtin:default";
  platform::BackendChoice backend = platform::BackendChoice::kAuto;  // the first backend shown
  platform::PlatformChoice platform = platform::PlatformChoice::kAuto;
  int width = 640;  // the rendered frame; the window opens at this size
  int height = 480;
  std::string script;  // demo_script.hpp; empty: interactive
  bool ssao = false;   // the ssao toggle's first state (line-integral VO)
  bool allow_outside_files = false;
};

// Runs until the window closes (or the script ends). Prints each backend's frame-time summary
// on stdout at the end. Errors: no display, no GL context, a bad script, a render error while
// scripted (interactive render errors show on the panel).
core::Status run_window(const WindowDesc& desc);

}  // namespace twinlight::demo
