// gl_device.hpp: the loaded GL 4.5 entry points of one context plus its error reporting (a
// KHR_debug callback and glGetError after every pass) and the pass timer.
#pragma once

#include <glad/gl.h>

#include <chrono>
#include <string>
#include <vector>

#include "core/frame.hpp"

namespace modern {

class GlDevice {
 public:
  GladGLContext gl{};
  bool software = true;  // llvmpipe/softpipe: time with glFinish + CPU clock, not timer queries
  std::string renderer;

  void install_debug_callback();
  // Empty when no GL error happened since the last call; otherwise every message, joined.
  std::string take_errors(const char* where);
  void record(const std::string& message) { errors_.push_back(message); }

 private:
  std::vector<std::string> errors_;
};

// Brackets one pass: glFinish + steady clock on software GL, GL_TIME_ELAPSED on a GPU.
class PassTimer {
 public:
  PassTimer(GlDevice& d, core::Frame* frame, const char* name, bool enabled);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

 private:
  GlDevice& d_;
  core::Frame* frame_;
  const char* name_;
  bool enabled_;
  GLuint query_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace modern
