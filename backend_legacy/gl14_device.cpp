#include "backend_legacy/gl14_device.hpp"

#include <cstdio>

namespace legacy {

std::string Gl14Device::take_errors(const char* where) {
  std::string all;
  for (GLenum e = gl.GetError(); e != GL_NO_ERROR; e = gl.GetError()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " 0x%04x", e);
    all += buf;
  }
  return all.empty() ? all : std::string("GL error in ") + where + ":" + all;
}

PassTimer::PassTimer(Gl14Device& d, core::Frame* frame, const char* name, bool enabled)
    : d_(d), frame_(frame), name_(name), enabled_(enabled) {
  if (!enabled_) return;
  d_.gl.Finish();
  start_ = std::chrono::steady_clock::now();
}

PassTimer::~PassTimer() {
  if (!enabled_) return;
  d_.gl.Finish();
  frame_->pass_ms[name_] +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace legacy
