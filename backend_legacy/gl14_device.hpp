// gl14_device.hpp: the GL 1.4 compatibility entry points of one context, glGetError checks, and
// the pass timer (glFinish + CPU clock: GL 1.4 has no timer queries, and llvmpipe's read nothing).
#pragma once

#include <glad/gl.h>

#include <chrono>
#include <optional>
#include <string>

#include "core/base/frame.hpp"

namespace twinlight::legacy {

struct Gl14Device {
  GladGLContext gl{};
  // Nothing when glGetError reports nothing; else every pending error, named by where.
  std::optional<std::string> take_errors(const char* where);
};

class PassTimer {
 public:
  PassTimer(Gl14Device& d, core::Frame* frame, core::Pass pass, bool enabled);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

 private:
  Gl14Device& d_;
  core::Frame* frame_;
  core::Pass pass_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace twinlight::legacy
