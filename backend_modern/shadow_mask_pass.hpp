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
  // Draws into `target`'s g channel only (colour mask), full screen.
  void draw(const core::FramePlan& plan, GLuint depth_texture, GLuint shadow_array, GLuint target,
            core::Frame* frame, bool time_passes);

 private:
  GlDevice& d_;
  GLuint programs_[2] = {0, 0};  // [0] the rotated taps, [1] the grid
  GLuint vao_ = 0;
};

}  // namespace twinlight::modern
