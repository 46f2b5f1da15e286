#include "backend_modern/gl_device.hpp"

namespace twinlight::modern {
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

std::optional<std::string> GlDevice::take_errors(const char* where) {
  for (GLenum e = gl.GetError(); e != GL_NO_ERROR; e = gl.GetError()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "glGetError 0x%04x", e);
    errors_.push_back(buf);
  }
  if (errors_.empty()) return std::nullopt;
  std::string all = std::string("GL error in ") + where + ":";
  for (const std::string& m : errors_) all += " " + m + ";";
  errors_.clear();
  return all;
}

void GlDevice::begin_pass(const PassState& s) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
  gl.Viewport(0, 0, s.width, s.height);
  s.depth_test ? gl.Enable(GL_DEPTH_TEST) : gl.Disable(GL_DEPTH_TEST);
  gl.DepthFunc(s.depth_func);
  gl.DepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
  if (s.cull == GL_NONE) {
    gl.Disable(GL_CULL_FACE);
  } else {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(s.cull);
  }
  s.depth_clamp ? gl.Enable(GL_DEPTH_CLAMP) : gl.Disable(GL_DEPTH_CLAMP);
  s.blend ? gl.Enable(GL_BLEND) : gl.Disable(GL_BLEND);
  gl.BlendFunc(s.blend_src, s.blend_dst);
  gl.BlendEquation(s.blend_equation);
  gl.ColorMask(s.color_mask[0], s.color_mask[1], s.color_mask[2], s.color_mask[3]);
}

GLuint GlDevice::create_texture(const TextureDesc& t) {
  GLuint tex = 0;
  if (t.layers > 0) {
    gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &tex);
    gl.TextureStorage3D(tex, 1, t.format, t.width, t.height, t.layers);
  } else {
    gl.CreateTextures(GL_TEXTURE_2D, 1, &tex);
    gl.TextureStorage2D(tex, 1, t.format, t.width, t.height);
  }
  gl.TextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GLint(t.filter));
  gl.TextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GLint(t.filter));
  gl.TextureParameteri(tex, GL_TEXTURE_WRAP_S, GLint(t.wrap));
  gl.TextureParameteri(tex, GL_TEXTURE_WRAP_T, GLint(t.wrap));
  if (t.wrap == GL_CLAMP_TO_BORDER) gl.TextureParameterfv(tex, GL_TEXTURE_BORDER_COLOR, t.border.data());
  if (t.depth_compare) {
    gl.TextureParameteri(tex, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TextureParameteri(tex, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
  return tex;
}

GLuint GlDevice::create_framebuffer(GLuint texture, bool depth, int layer) {
  GLuint fbo = 0;
  gl.CreateFramebuffers(1, &fbo);
  const GLenum attachment = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0;
  if (layer >= 0)
    gl.NamedFramebufferTextureLayer(fbo, attachment, texture, 0, layer);
  else
    gl.NamedFramebufferTexture(fbo, attachment, texture, 0);
  if (depth) gl.NamedFramebufferDrawBuffer(fbo, GL_NONE);
  if (gl.CheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    record("a render target's framebuffer is incomplete");
  return fbo;
}

PassTimer::PassTimer(GlDevice& d, core::Frame* frame, core::Pass pass, bool enabled)
    : d_(d), frame_(frame), pass_(pass), enabled_(enabled) {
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
  frame_->pass_ms[pass_] += ms;
}

}  // namespace twinlight::modern
