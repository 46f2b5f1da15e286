// shadow_mask_pass.hpp: the deferred sun shadow mask (shaders/shadow_mask.frag): from the depth
// pre-pass, each pixel's view position, its cascade, and a 4x4 Gaussian-weighted PCF of
// hardware compares with a receiver-plane depth bias (Isidoro), written into the g channel of
// the shared AO/shadow target so that the 5x5 cross-bilateral filter smooths it with the AO
// (backend_modern/ssao_pass.hpp). Timed as shadow_mask.
#pragma once

#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class ShadowMaskPass {
 public:
  explicit ShadowMaskPass(GlDevice& d) : d_(d) {}
  ~ShadowMaskPass();
  core::Status init();
  // Draws into the texture `target`'s g and a channels only (colour mask), full screen: the
  // first look everywhere, then the retake where its taps disagreed.
  void draw(const core::FramePlan& plan, GLuint depth_texture, GLuint shadow_array, GLuint target,
            core::Frame* frame, bool time_passes);

 private:
  GlDevice& d_;
  // Draws into `target` and this pass's marks (a depth texture of the frame's size).
  void ensure(GLuint target, int width, int height);
  void set_uniforms(const GLuint programs[2], const core::FramePlan& plan);  // to both
  GLuint programs_[2][2] = {};  // [retake][grid]: [0] the first look, [1] the retake
  GLuint vao_ = 0;
  GLuint fbo_ = 0, marks_ = 0, target_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace twinlight::modern
