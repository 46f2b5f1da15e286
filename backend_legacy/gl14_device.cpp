#include "backend_legacy/gl14_device.hpp"

#include <cstdio>

namespace twinlight::legacy {

std::optional<std::string> Gl14Device::take_errors(const char* where) {
  std::string all;
  for (GLenum e = gl.GetError(); e != GL_NO_ERROR; e = gl.GetError()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " 0x%04x", e);
    all += buf;
  }
  if (all.empty()) return std::nullopt;
  return std::string("GL error in ") + where + ":" + all;
}

PassTimer::PassTimer(Gl14Device& d, core::Frame* frame, core::Pass pass, bool enabled)
    : d_(d), frame_(frame), pass_(pass), enabled_(enabled) {
  if (!enabled_) return;
  d_.gl.Finish();
  start_ = std::chrono::steady_clock::now();
}

PassTimer::~PassTimer() {
  if (!enabled_) return;
  d_.gl.Finish();
  frame_->pass_ms[pass_] +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace twinlight::legacy
