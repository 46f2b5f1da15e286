// forward_pass.hpp: the main pass. Reads the plan's matrices, view-space SH polynomial and sun;
// writes colour and, when asked, the ambient/direct/normal/depth AOV targets. Multi-draw
// (FramePlan::submission): one call for each run of draws that share a base-colour texture, in
// plan order (GL 4.5 core has no bindless, and a texture array would need one size for all);
// per-draw: a call an object.
#pragma once

#include <vector>

#include "backend_modern/draw_stream.hpp"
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
  // `stream` holds this frame's per-draw data when the plan submits by multi-draw.
  void draw(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
            const TextureCache& textures, RenderTargets& targets, GLuint volume_keep, GLuint ao,
            bool with_aovs);
  // The filtered AO/shadow target whose g channel shadows the sun in the next draws (0: lit).
  void set_shadow(GLuint filtered) { shadow_ = filtered; }
  // Per draw, whether the occlusion queries found it visible (null: every main-visible draw).
  void set_visible(const std::vector<uint8_t>* visible) { visible_ = visible; }
  // Multi-draw: stages the main pass's commands into `stream` (DrawStream::stage) ahead of the
  // pass, for a compute pass to cull; draw() stages them itself when this was not called. The
  // stream keeps the `copies` of them asked for (DrawStream::stage).
  void prepare(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
               StagedCopies copies = {});
  const std::vector<int>& staged_slots() const { return slots_; }  // after prepare()

 private:
  GlDevice& d_;
  GLuint shadow_ = 0;
  const std::vector<uint8_t>* visible_ = nullptr;
  GLuint color_only_ = 0;  // variant writing colour alone (benchmarks, plain renders)
  GLuint with_aovs_ = 0;   // variant writing every AOV target too
  GLuint multi_[2] = {};   // the two with TL_MULTI_DRAW: colour only, with AOVs
  struct Run {
    int texture;
    size_t first, count;  // a range of the staged commands
  };
  std::vector<int> slots_;  // the staged commands' slots, in plan order
  std::vector<Run> runs_;   // one multi-draw call each
  bool prepared_ = false;
  void draw_multi(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
                  const TextureCache& textures);
  bool drawn(const core::FramePlan& plan, size_t i) const;
  void draw_each(const core::FramePlan& plan, const MeshCache& meshes,
                 const TextureCache& textures, GLuint prog);
};

}  // namespace twinlight::modern
