// headless.hpp: `twinlight demo --headless`: the demo's state (demo_state.hpp) along a camera
// path, the scene file's `camera_path` when it has one, else the builtin orbit (headless_camera),
// rendered on one backend exactly as `twinlight render` does, to numbered PNGs (frame_0000.png
// ...) and contact_sheet.png. A progress bar goes to stderr only when stderr is a terminal. The
// same path gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::demo {

struct HeadlessDesc {
  std::string scene = "builtin:default";
  platform::BackendChoice backend = platform::BackendChoice::kAuto;
  platform::PlatformChoice platform = platform::PlatformChoice::kAuto;
  int width = 640;
  int height = 480;
  int frames = 24;
  std::string out_dir = "demo_out";
  bool allow_outside_files = false;
  bool ssao = false;  // line-integral VO (modern only)
};

struct HeadlessResult {
  std::string reason;        // backend and platform, and why
  int camera_path_keys = 0;  // the scene's camera_path that was followed; 0: the builtin orbit
  std::vector<std::string> frame_files;
  std::string contact_sheet;
  double median_frame_ms = 0.0;  // plan + render + readback, per frame
  double median_plan_ms = 0.0;
};

core::Result<HeadlessResult> run_headless(const HeadlessDesc& desc);

}  // namespace twinlight::demo
