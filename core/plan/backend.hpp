// backend.hpp: the one interface through which the program reaches a backend. A backend is made
// from a GL context's get_proc_address (it loads its own entry points, per context) and turns a
// FramePlan into a Frame. No GL type appears here: core stays free of GL.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/frame.hpp"
#include "core/frame_plan.hpp"

namespace core {

using GetProcAddress = std::function<void*(const char* name)>;

struct FrameRequest {
  std::vector<std::string> aovs;  // names from all_aov_names(); unsupported ones are an error
  bool time_passes = false;       // fill Frame::pass_ms (glFinish + CPU clock around each pass)
  bool read_color = true;         // read the colour back into Frame::color
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> supported_aovs() const = 0;
  // How passes are timed here ("glFinish+cpu_clock" on llvmpipe, "GL_TIME_ELAPSED" on a GPU).
  virtual std::string timing_method() const = 0;
  virtual Result<Frame> render(const FramePlan& plan, const FrameRequest& request) = 0;
};

}  // namespace core
