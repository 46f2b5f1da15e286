// render_targets.hpp: the offscreen framebuffer of the modern path: sRGB-encoded colour (RGBA8),
// the float AOV targets (ambient, direct, normal: RGBA32F; linear depth, volume: R32F) and a depth
// buffer, or the depth pre-pass's, so that each pixel is shaded once.
#pragma once

#include "backend_modern/gl_device.hpp"

namespace twinlight::modern {

enum Attachment { kColor = 0, kAmbient, kDirect, kNormal, kDepthLinear, kVolume, kAttachmentCount };

class RenderTargets {
 public:
  explicit RenderTargets(GlDevice& d) : d_(d) {}
  ~RenderTargets();
  void ensure(int width, int height);
  GLuint fbo() const { return fbo_; }
  // Selects the draw buffers: colour only, or colour and every AOV target.
  void select(bool with_aovs);
  // Clears colour (and the AOVs), and the depth buffer unless it is the pre-pass's.
  void clear(bool with_aovs);
  // The depth the main pass tests against: the pre-pass's depth texture (0: the framebuffer's
  // own depth buffer, which the main pass fills itself).
  void use_depth(GLuint prepass_depth);
  bool depth_prefilled() const { return prepass_depth_ != 0; }

 private:
  void release();
  GlDevice& d_;
  int width_ = 0, height_ = 0;
  GLuint fbo_ = 0, depth_ = 0, prepass_depth_ = 0;
  GLuint tex_[kAttachmentCount] = {};
};

}  // namespace twinlight::modern
