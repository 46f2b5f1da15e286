// render_targets.hpp: the offscreen framebuffer of the modern path: sRGB-encoded colour (RGBA8),
// the float AOV targets (ambient, direct, normal: RGBA32F; linear depth, volume: R32F) and a depth
// buffer.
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
  void clear(bool with_aovs);

 private:
  void release();
  GlDevice& d_;
  int width_ = 0, height_ = 0;
  GLuint fbo_ = 0, depth_ = 0;
  GLuint tex_[kAttachmentCount] = {};
};

}  // namespace twinlight::modern
