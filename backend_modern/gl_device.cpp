#include "backend_modern/gl_device.hpp"

namespace modern {
namespace {

void GLAD_API_PTR on_debug(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                           const GLchar* message, const void* user) {
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    static_cast<GlDevice*>(const_cast<void*>(user))->record(message);
  }
}

}  // namespace

void GlDevice::install_debug_callback() {
  gl.Enable(GL_DEBUG_OUTPUT);
  gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  gl.DebugMessageCallback(on_debug, this);
}

std::string GlDevice::take_errors(const char* where) {
  for (GLenum e = gl.GetError(); e != GL_NO_ERROR; e = gl.GetError()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "glGetError 0x%04x", e);
    errors_.push_back(buf);
  }
  if (errors_.empty()) return {};
  std::string all = std::string("GL error in ") + where + ":";
  for (const std::string& m : errors_) all += " " + m + ";";
  errors_.clear();
  return all;
}

PassTimer::PassTimer(GlDevice& d, core::Frame* frame, const char* name, bool enabled)
    : d_(d), frame_(frame), name_(name), enabled_(enabled) {
  if (!enabled_) return;
  if (d_.software) {
    d_.gl.Finish();
    start_ = std::chrono::steady_clock::now();
  } else {
    d_.gl.CreateQueries(GL_TIME_ELAPSED, 1, &query_);
    d_.gl.BeginQuery(GL_TIME_ELAPSED, query_);
  }
}

PassTimer::~PassTimer() {
  if (!enabled_) return;
  double ms = 0.0;
  if (d_.software) {
    d_.gl.Finish();
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
             .count();
  } else {
    d_.gl.EndQuery(GL_TIME_ELAPSED);
    GLuint64 ns = 0;
    d_.gl.GetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    d_.gl.DeleteQueries(1, &query_);
    ms = double(ns) * 1e-6;
  }
  frame_->pass_ms[name_] += ms;
}

}  // namespace modern
