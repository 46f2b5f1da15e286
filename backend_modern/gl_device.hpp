// gl_device.hpp: the loaded GL 4.5 entry points of one context plus its error reporting (a
// KHR_debug callback and glGetError after every pass) and the pass timer.
#pragma once

#include <glad/gl.h>

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/base/frame.hpp"

namespace twinlight::modern {

// The pipeline state one pass draws with. GlDevice::begin_pass sets every field, so a pass
// depends on nothing the pass before it left and restores nothing after itself.
struct PassState {
  GLuint framebuffer = 0;
  int width = 0, height = 0;  // the viewport
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_write = true;
  GLenum cull = GL_BACK;  // GL_BACK, GL_FRONT, or GL_NONE: no culling
  bool depth_clamp = false;
  bool blend = false;
  GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
  GLenum blend_equation = GL_FUNC_ADD;  // GL_MIN / GL_MAX ignore the factors
  std::array<GLboolean, 4> color_mask{GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
};

// A render target's texture: sokol-style, TextureDesc{GL_R32F, w, h} is a nearest-filtered,
// edge-clamped 2D texture.
struct TextureDesc {
  GLenum format = GL_RGBA8;
  int width = 0, height = 0;
  int layers = 0;  // 0: GL_TEXTURE_2D; n: a GL_TEXTURE_2D_ARRAY of n layers
  GLenum filter = GL_NEAREST;
  GLenum wrap = GL_CLAMP_TO_EDGE;  // GL_CLAMP_TO_BORDER takes `border`
  std::array<float, 4> border{0.0f, 0.0f, 0.0f, 0.0f};
  bool depth_compare = false;  // GL_COMPARE_REF_TO_TEXTURE with GL_LEQUAL (shadow maps)
};

class GlDevice {
 public:
  GladGLContext gl{};
  bool software = true;  // llvmpipe/softpipe: time with glFinish + CPU clock, not timer queries
  std::string renderer;

  void install_debug_callback();
  // Nothing when no GL error happened since the last call; otherwise every message, joined.
  std::optional<std::string> take_errors(const char* where);
  void record(const std::string& message) { errors_.push_back(message); }

  // Applies the whole of `s`: framebuffer, viewport, depth, culling, blending, colour mask.
  void begin_pass(const PassState& s);
  GLuint create_texture(const TextureDesc& t);
  // A framebuffer drawing into one colour texture, or (a depth format) depth only, no colour.
  GLuint create_framebuffer(GLuint texture, bool depth, int layer = -1);

 private:
  std::vector<std::string> errors_;
};

// Brackets one pass: glFinish + steady clock on software GL, GL_TIME_ELAPSED on a GPU.
class PassTimer {
 public:
  PassTimer(GlDevice& d, core::Frame* frame, core::Pass pass, bool enabled);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

 private:
  GlDevice& d_;
  core::Frame* frame_;
  core::Pass pass_;
  bool enabled_;
  GLuint query_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace twinlight::modern
