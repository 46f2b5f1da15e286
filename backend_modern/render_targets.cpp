#include "backend_modern/render_targets.hpp"

namespace twinlight::modern {

RenderTargets::~RenderTargets() {
  release();
}

void RenderTargets::release() {
  if (!fbo_) return;
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteRenderbuffers(1, &depth_);
  d_.gl.DeleteTextures(kAttachmentCount, tex_);
  fbo_ = 0;
}

void RenderTargets::ensure(int width, int height) {
  if (fbo_ && width == width_ && height == height_) return;
  release();
  auto& gl = d_.gl;
  static const GLenum kFormats[kAttachmentCount] = {GL_RGBA8,   GL_RGBA32F, GL_RGBA32F,
                                                    GL_RGBA32F, GL_R32F,    GL_R32F};
  gl.CreateFramebuffers(1, &fbo_);
  for (int i = 0; i < kAttachmentCount; ++i) {
    tex_[i] = d_.create_texture({.format = kFormats[i], .width = width, .height = height});
    gl.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0 + i, tex_[i], 0);
  }
  gl.CreateRenderbuffers(1, &depth_);
  gl.NamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
  gl.NamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  prepass_depth_ = 0;
  width_ = width;
  height_ = height;
}

void RenderTargets::use_depth(GLuint prepass_depth) {
  // Attached every frame, not only when the name changes: a pre-pass texture made again may
  // come back under the same name.
  if (prepass_depth)
    d_.gl.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, prepass_depth, 0);
  else
    d_.gl.NamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  prepass_depth_ = prepass_depth;
}

void RenderTargets::select(bool with_aovs) {
  static const GLenum kAll[kAttachmentCount] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                                GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3,
                                                GL_COLOR_ATTACHMENT4, GL_COLOR_ATTACHMENT5};
  d_.gl.NamedFramebufferDrawBuffers(fbo_, with_aovs ? kAttachmentCount : 1, kAll);
}

void RenderTargets::clear(bool with_aovs) {
  const float zero[4] = {0, 0, 0, 0};
  const float black[4] = {0, 0, 0, 1};
  d_.gl.ClearNamedFramebufferfv(fbo_, GL_COLOR, 0, black);
  if (with_aovs) {
    for (int i = 1; i < kAttachmentCount; ++i)
      d_.gl.ClearNamedFramebufferfv(fbo_, GL_COLOR, i, zero);
  }
  if (prepass_depth_) return;
  const float one = 1.0f;
  d_.gl.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
}

}  // namespace twinlight::modern
