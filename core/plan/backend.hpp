// backend.hpp: the one interface through which the program reaches a backend. A backend is made
// from a GL context's get_proc_address (it loads its own entry points, per context) and turns a
// FramePlan into a Frame. No GL type appears here: core stays free of GL.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::core {

using GetProcAddress = std::function<void*(const char* name)>;

// Which backend a Backend is (the null backend draws nothing: core/plan/null_backend.hpp).
enum class BackendKind { kModern, kLegacy, kNull };
std::string_view backend_name(BackendKind kind);  // "modern", "legacy", "null"
// What to plan for a backend: only what it reads. The null backend takes any plan.
PlanTarget plan_target(BackendKind kind);

struct FrameRequest {
  AovSet aovs;  // unsupported ones are an error
  bool time_passes = false;       // fill Frame::pass_ms (glFinish + CPU clock around each pass)
  bool read_color = true;         // read the colour back into Frame::color
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual BackendKind kind() const = 0;
  std::string name() const { return std::string(backend_name(kind())); }
  virtual AovSet supported_aovs() const = 0;
  // How passes are timed here ("glFinish+cpu_clock" on llvmpipe, "GL_TIME_ELAPSED" on a GPU).
  virtual std::string timing_method() const = 0;
  virtual Result<Frame> render(const FramePlan& plan, const FrameRequest& request) = 0;
};

}  // namespace twinlight::core
