// depth_prepass.hpp: depth-only draws (position-only stream) into a depth texture, from which the
// volume, SSAO and shadow-mask passes rebuild view-space positions. Runs only when the plan has a
// pass that needs it. draw_back() fills a second layer with front faces culled: the nearest back
// face, where a closed object seen in front ends (SsaoPlan::back_faces); with vo's third layer
// both come from one pass over both faces (draw_back_and_second_front). Every layer draws the
// main-visible objects in one multi-draw call, or one call each (FramePlan::submission). Under
// Hi-Z the pre-pass draws its occluders first and the rest as HizCulling left it (the depth is
// the same), and vo's two layers draw their own culled list, whose boxes were grown by the SSAO
// radius: a draw farther than R from every visible point reaches no sample.
#pragma once

#include <vector>

#include "backend_modern/draw_stream.hpp"
#include "backend_modern/gl_device.hpp"
#include "backend_modern/mesh_cache.hpp"
#include "core/base/error.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class DepthPrepass {
 public:
  explicit DepthPrepass(GlDevice& d) : d_(d) {}
  ~DepthPrepass();
  core::Status init();
  // `stream` holds this frame's per-draw data when the plan submits by multi-draw. With
  // `occluders_only`, the occluders alone (DrawItem::occluder): draw_rest() then adds the rest
  // list HizCulling culled against their pyramid (DrawStream::rest_commands).
  void draw(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
            bool occluders_only = false);
  void draw_rest(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream);
  // `culled`: draw the stream's layer list (DrawStream::layer_commands), culled by HizCulling.
  void draw_back(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
                 bool culled);
  GLuint depth_texture() const { return depth_; }
  GLuint back_texture() const { return back_; }
  // After draw, in place of draw_back when vo asks for the second front layer: one pass over both
  // faces (shaders/depth_back_and_second_front.frag) into an RG32F texel of window depths (1:
  // none), r the nearest back face behind the first surface seen, g the nearest front face behind
  // it (SsaoPlan::second_front).
  void draw_back_and_second_front(const core::FramePlan& plan, const MeshCache& meshes,
                                  DrawStream& stream, bool culled);
  GLuint back_and_second_front_texture() const { return second_tex_; }
  GLuint fbo() const { return fbo_; }

 private:
  void ensure(int width, int height);
  // What a depth pass draws: every main-visible draw, the occluders among them, or a list the
  // stream staged and HizCulling culled.
  enum class Source { kMainVisible, kOccluders, kLayerList, kRestList };
  GlDevice& d_;
  void draw_layer(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
                  const PassState& pass, GLuint single, GLuint multi_program, Source source,
                  bool clear = true);
  std::vector<int> slots_;
  GLuint multi_ = 0;  // depth.vert with TL_MULTI_DRAW
  GLuint program_ = 0, fbo_ = 0, depth_ = 0, back_fbo_ = 0, back_ = 0;
  GLuint second_ = 0, second_multi_ = 0, second_fbo_ = 0, second_tex_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace twinlight::modern
