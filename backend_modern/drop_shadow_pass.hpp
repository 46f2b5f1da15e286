// drop_shadow_pass.hpp: the main character's drop shadow on the modern path (the talk's "render
// it as geometry into the shadow mask"): the caster's depth rendered straight down through the
// box core planned (core::DropShadowPlan; the greatest depth is kept, so the map holds the
// caster's lowest surface and the caster never shadows itself), then the box itself rasterised
// (its back faces, shaders/drop_shadow_box.vert) running shaders/drop_shadow.frag on its footprint
// alone, writing the b channel of the shared AO/shadow target before the 5x5
// cross-bilateral filter: thickness check, one compare, no PCF. Both parts are timed together as
// drop_shadow.
#pragma once

#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class DropShadowPass {
 public:
  explicit DropShadowPass(GlDevice& d) : d_(d) {}
  ~DropShadowPass();
  core::Status init();
  // The caster from above into the pass's own depth map (binds its framebuffer).
  void draw_map(const core::FramePlan& plan, const MeshCache& meshes, core::Frame* frame,
                bool time_passes);
  // Into `target`'s b channel only (colour mask), full screen.
  void draw_mask(const core::FramePlan& plan, GLuint depth_texture, GLuint target,
                 core::Frame* frame, bool time_passes);

 private:
  void ensure(int resolution);
  GlDevice& d_;
  GLuint depth_program_ = 0, mask_program_ = 0, vao_ = 0, tex_ = 0, fbo_ = 0;
  int resolution_ = 0;
};

}  // namespace twinlight::modern
