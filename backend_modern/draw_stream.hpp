// draw_stream.hpp: multi-draw submission. Once a frame the plan's per-draw data (both matrices,
// the normal matrix, albedo, whether a texture is bound, the shadow cookie) goes into one buffer,
// a slot per entry of FramePlan::draws; a pass then draws a list of those slots with one
// glMultiDrawElementsIndirect, each command's baseInstance the slot. The buffer feeds the mesh
// VAO's binding 1 with divisor 1, so the slot's data reaches forward.vert and depth.vert (built
// with TL_MULTI_DRAW) as per-instance attributes: portable GL 4.5 (no gl_BaseInstance or
// gl_DrawID without an extension, no storage buffer in the vertex stage needed), and on
// llvmpipe fetched once per draw where a storage-buffer read is a gather per vertex.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

// One slot (std430 layout: a mat3 takes three vec4 columns; the ints pack after vec3 albedo).
// Attribute locations: 3-6 model-view, 7-10 model, 11-13 normal matrix, 14 albedo, 15 the ints.
struct DrawData {
  float model[16];
  float model_view[16];
  float normal_view[12];
  float albedo[3];
  int use_texture;
  int shadow_cookie;
  int pad[3];
};
static_assert(sizeof(DrawData) == 208 && offsetof(DrawData, shadow_cookie) == 192,
              "std430: the normal matrix's columns padded, the ints packed after albedo");

// Copies of the staged commands that DrawStream keeps beside them, each culled by HizCulling by
// its own rule and drawn whole.
struct StagedCopies {
  bool layers = false;        // vo's depth layers (DrawStream::draw_layer_staged)
  bool prepass_rest = false;  // the pre-pass's draws that are not occluders (draw_rest_staged)
};

class DrawStream {
 public:
  explicit DrawStream(GlDevice& d) : d_(d) {}
  ~DrawStream();
  // Writes every draw's data (multi-draw frames) and attaches the buffer to `vao` (every frame:
  // the core profile wants a buffer behind each enabled attribute, read or not).
  void upload(const core::FramePlan& plan, bool multi_draw, GLuint vao);
  // One call drawing `slots` (indices into plan.draws), in that order. The arena VAO and the
  // program must be bound.
  void draw(const core::FramePlan& plan, const MeshCache& meshes, std::span<const int> slots);
  // The main pass's commands, written ahead of it so that a compute pass may cull them in place
  // (HizCulling): stage() uploads a command per slot, draw_staged() draws a range of them.
  // `copies`: copies of the list, each culled by the compute pass by its own rule.
  void stage(const core::FramePlan& plan, const MeshCache& meshes, const std::vector<int>& slots,
             StagedCopies copies = {});
  GLuint staged_commands() const { return staged_; }
  size_t staged_count() const { return staged_count_; }
  void draw_staged(size_t first, size_t count);
  GLuint layer_commands() const { return copies_.layers ? layer_staged_ : 0; }
  void draw_layer_staged();
  // The rest list starts with every occluder's command at no instance (DrawItem::occluder).
  GLuint rest_commands() const { return copies_.prepass_rest ? rest_staged_ : 0; }
  void draw_rest_staged();

  // One indirect command (GL's DrawElementsIndirectCommand), 20 bytes.
  struct Command {
    GLuint count, instance_count, first_index;
    GLint base_vertex;
    GLuint base_instance;
  };

 private:
  GlDevice& d_;
  GLuint data_ = 0, commands_ = 0, attached_ = 0, staged_ = 0, layer_staged_ = 0, rest_staged_ = 0;
  size_t staged_count_ = 0;
  StagedCopies copies_;
  std::vector<DrawData> data_scratch_;
  std::vector<Command> command_scratch_;
  void fill(const core::FramePlan& plan, const MeshCache& meshes, std::span<const int> slots);
  void upload_commands(GLuint buffer);  // command_scratch_, into a new store of `buffer`
  void draw_commands(GLuint buffer, size_t first, size_t count);
};

}  // namespace twinlight::modern
