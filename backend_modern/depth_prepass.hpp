// depth_prepass.hpp: depth-only draws (position-only stream) into a depth texture, from which the
// volume pass rebuilds view-space positions. Runs only when the plan has a pass that needs it.
#pragma once

#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/error.hpp"
#include "core/frame_plan.hpp"

namespace modern {

class DepthPrepass {
 public:
  explicit DepthPrepass(GlDevice& d) : d_(d) {}
  ~DepthPrepass();
  core::Result<bool> init();
  void draw(const core::FramePlan& plan, const MeshCache& meshes);
  GLuint depth_texture() const { return depth_; }
  GLuint fbo() const { return fbo_; }

 private:
  void ensure(int width, int height);
  GlDevice& d_;
  GLuint program_ = 0, fbo_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace modern
