// gl14_device.hpp: the GL 1.4 compatibility entry points of one context, glGetError checks, and
// the pass timer (glFinish + CPU clock: GL 1.4 has no timer queries, and llvmpipe's read nothing).
#pragma once

#include <glad/gl.h>

#include <chrono>
#include <string>

#include "core/frame.hpp"

namespace legacy {

struct Gl14Device {
  GladGLContext gl{};
  // Empty when glGetError reports nothing; else every pending error, named by where.
  std::string take_errors(const char* where);
};

class PassTimer {
 public:
  PassTimer(Gl14Device& d, core::Frame* frame, const char* name, bool enabled);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

 private:
  Gl14Device& d_;
  core::Frame* frame_;
  const char* name_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace legacy
