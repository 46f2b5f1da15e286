// shadow_cascade_pass.hpp: the sun's cascades, rendered depth-only (depth.vert: the
// position-only stream) into one GL_DEPTH_COMPONENT32F 2D array, a layer per cascade, at the
// plan's low resolution (512x512 by default). Depth clamp is on: casters in front of a
// cascade's pancaked near plane are flattened onto it (core/shadows/cascades.hpp). Each cascade draws
// the caster list core culled for it (core/shadows/shadow_plan.hpp), timed as shadow_cascade_N:
// in one multi-draw call, or a call a caster (FramePlan::submission).
#pragma once

#include "backend_modern/draw_stream.hpp"
#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class ShadowCascadePass {
 public:
  explicit ShadowCascadePass(GlDevice& d) : d_(d) {}
  ~ShadowCascadePass();
  core::Status init();
  // `stream` holds this frame's per-draw data when the plan submits by multi-draw.
  void draw(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
            core::Frame* frame, bool time_passes);
  // The depth array, set up for hardware compare (sampler2DArrayShadow, linear: 2x2 PCF a tap).
  GLuint depth_array() const { return tex_; }

 private:
  void ensure(int resolution, int layers);
  void release();
  GlDevice& d_;
  GLuint multi_ = 0;  // depth.vert with TL_MULTI_DRAW
  GLuint program_ = 0, tex_ = 0;
  GLuint fbo_[core::kMaxCascades] = {};
  int resolution_ = 0, layers_ = 0;
};

}  // namespace twinlight::modern
