// draw_stream.hpp: multi-draw submission. Once a frame the plan's per-draw data (both matrices,
// the normal matrix, albedo, whether a texture is bound, the shadow cookie) goes into one std430
// storage buffer, a slot per entry of FramePlan::draws; a pass then draws a list of those slots
// with one glMultiDrawElementsIndirect, each command's baseInstance the slot, which MeshCache's
// per-instance slot attribute hands to forward.vert / depth.vert (built with TL_MULTI_DRAW) as
// a_draw.
#pragma once

#include <vector>

#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

// The shaders' DrawData, std430: a mat3 takes three vec4 columns; vec3 albedo then the int packs.
struct DrawData {
  float model[16];
  float model_view[16];
  float normal_view[12];
  float albedo[3];
  int use_texture;
  int shadow_cookie;
  int pad[3];
};
static_assert(sizeof(DrawData) == 208, "must match DrawData in forward.vert and depth.vert");

class DrawStream {
 public:
  explicit DrawStream(GlDevice& d) : d_(d) {}
  ~DrawStream();
  // Writes every draw's data; the binding is made again by each draw(), so passes that use no
  // storage buffer are not affected.
  void upload(const core::FramePlan& plan);
  // One call drawing `slots` (indices into plan.draws), in that order. The arena VAO and the
  // program must be bound.
  void draw(const core::FramePlan& plan, const MeshCache& meshes, const std::vector<int>& slots);

 private:
  GlDevice& d_;
  GLuint data_ = 0, commands_ = 0;
  std::vector<DrawData> data_scratch_;
  struct Command {
    GLuint count, instance_count, first_index;
    GLint base_vertex;
    GLuint base_instance;
  };
  std::vector<Command> command_scratch_;
};

}  // namespace twinlight::modern
