// forward_pass.hpp: the main pass. Reads the plan's matrices, view-space SH polynomial and sun;
// writes colour and, when asked, the ambient/direct/normal/depth AOV targets.
#pragma once

#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "backend_modern/render_targets.hpp"
#include "backend_modern/texture_cache.hpp"
#include "core/base/error.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class ForwardPass {
 public:
  explicit ForwardPass(GlDevice& d) : d_(d) {}
  ~ForwardPass();
  core::Status init();
  // volume_keep: the volume pass's buffer; ao: the filtered SSAO target (0 when not planned).
  void draw(const core::FramePlan& plan, const MeshCache& meshes, const TextureCache& textures,
            RenderTargets& targets, GLuint volume_keep, GLuint ao, bool with_aovs);
  // The filtered AO/shadow target whose g channel shadows the sun in the next draws (0: lit).
  void set_shadow(GLuint filtered) { shadow_ = filtered; }
  // Per draw, whether the occlusion queries found it visible (null: every main-visible draw).
  void set_visible(const std::vector<uint8_t>* visible) { visible_ = visible; }

 private:
  GlDevice& d_;
  GLuint shadow_ = 0;
  const std::vector<uint8_t>* visible_ = nullptr;
  GLuint color_only_ = 0;  // variant writing colour alone (benchmarks, plain renders)
  GLuint with_aovs_ = 0;   // variant writing every AOV target too
};

}  // namespace twinlight::modern
