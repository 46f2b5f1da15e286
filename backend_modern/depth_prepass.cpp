#include "backend_modern/depth_prepass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {
// A depth layer's pass: test and write, culling `cull`.
PassState layer_pass(const core::FramePlan& plan, GLuint fbo, GLenum cull) {
  return {.framebuffer = fbo,
          .width = plan.width,
          .height = plan.height,
          .depth_test = true,
          .cull = cull};
}

}  // namespace

DepthPrepass::~DepthPrepass() {
  d_.gl.DeleteProgram(program_);
  d_.gl.DeleteProgram(multi_);
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteTextures(1, &depth_);
  d_.gl.DeleteFramebuffers(1, &back_fbo_);
  d_.gl.DeleteTextures(1, &back_);
  d_.gl.DeleteProgram(second_);
  d_.gl.DeleteProgram(second_multi_);
  d_.gl.DeleteFramebuffers(1, &second_fbo_);
  d_.gl.DeleteTextures(1, &second_tex_);
}

core::Status DepthPrepass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  auto m = build_program(d_, "depth.vert", "depth.frag", "#define TL_MULTI_DRAW 1\n");
  if (!m) return m.error();
  multi_ = *m;
  auto a = build_program(d_, "depth.vert", "depth_back_and_second_front.frag", "");
  if (!a) return a.error();
  second_ = *a;
  auto am = build_program(d_, "depth.vert", "depth_back_and_second_front.frag",
                          "#define TL_MULTI_DRAW 1\n");
  if (!am) return am.error();
  second_multi_ = *am;
  return {};
}

void DepthPrepass::ensure(int width, int height) {
  if (fbo_ && width == width_ && height == height_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &depth_);
  gl.DeleteFramebuffers(1, &back_fbo_);
  gl.DeleteTextures(1, &back_);
  depth_ = d_.create_texture({.format = GL_DEPTH_COMPONENT32F, .width = width, .height = height});
  fbo_ = d_.create_framebuffer(depth_, true);
  back_ = d_.create_texture({.format = GL_DEPTH_COMPONENT32F, .width = width, .height = height});
  back_fbo_ = d_.create_framebuffer(back_, true);
  gl.DeleteFramebuffers(1, &second_fbo_);
  gl.DeleteTextures(1, &second_tex_);
  // Tested against the pre-pass's depth, which it does not write.
  second_tex_ = d_.create_texture({.format = GL_RG32F, .width = width, .height = height});
  second_fbo_ = d_.create_framebuffer(second_tex_, false);
  gl.NamedFramebufferTexture(second_fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  width_ = width;
  height_ = height;
}

void DepthPrepass::draw(const core::FramePlan& plan, const MeshCache& meshes,
                        DrawStream& stream, bool occluders_only) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, stream, layer_pass(plan, fbo_, GL_BACK), program_, multi_,
             occluders_only ? Source::kOccluders : Source::kMainVisible);
}

void DepthPrepass::draw_rest(const core::FramePlan& plan, const MeshCache& meshes,
                             DrawStream& stream) {
  // On top of the occluders' depth: not cleared.
  draw_layer(plan, meshes, stream, layer_pass(plan, fbo_, GL_BACK), program_, multi_,
             Source::kRestList, false);
}

void DepthPrepass::draw_back(const core::FramePlan& plan, const MeshCache& meshes,
                             DrawStream& stream, bool culled) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, stream, layer_pass(plan, back_fbo_, GL_FRONT), program_, multi_,
             culled ? Source::kLayerList : Source::kMainVisible);
}

void DepthPrepass::draw_back_and_second_front(const core::FramePlan& plan,
                                              const MeshCache& meshes, DrawStream& stream,
                                              bool culled) {
  ensure(plan.width, plan.height);
  auto& gl = d_.gl;
  const float none[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.ClearNamedFramebufferfv(second_fbo_, GL_COLOR, 0, none);
  // Both faces, each into its channel (shaders/depth_back_and_second_front.frag).
  draw_layer(plan, meshes, stream,
             {.framebuffer = second_fbo_,
              .width = plan.width,
              .height = plan.height,
              .depth_test = true,
              .depth_func = GL_GREATER,
              .depth_write = false,
              .cull = GL_NONE,
              .blend = true,
              .blend_equation = GL_MIN},
             second_, second_multi_, culled ? Source::kLayerList : Source::kMainVisible);
}

void DepthPrepass::draw_layer(const core::FramePlan& plan, const MeshCache& meshes,
                              DrawStream& stream, const PassState& pass, GLuint single,
                              GLuint multi_program, Source source, bool clear) {
  auto& gl = d_.gl;
  d_.begin_pass(pass);
  if (pass.depth_write && clear) {
    const float one = 1.0f;
    gl.ClearNamedFramebufferfv(pass.framebuffer, GL_DEPTH, 0, &one);
  }
  const bool multi = plan.submission == core::Submission::kMultiDraw;
  const GLuint prog = multi ? multi_program : single;
  gl.UseProgram(prog);
  gl.ProgramUniformMatrix4fv(prog, 1, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.BindVertexArray(meshes.vao());
  // Main-camera culling (core); the occluders first under Hi-Z (DrawItem::occluder).
  const auto wanted = [&](const core::DrawItem& d) {
    return d.main_visible && (source != Source::kOccluders || d.occluder);
  };
  if (multi && source == Source::kLayerList) {
    stream.draw_layer_staged();
  } else if (multi && source == Source::kRestList) {
    stream.draw_rest_staged();
  } else if (multi) {
    slots_.clear();
    for (size_t i = 0; i < plan.draws.size(); ++i) {
      if (wanted(plan.draws[i])) slots_.push_back(int(i));
    }
    stream.draw(plan, meshes, slots_);
  } else {
    gl.ProgramUniform1i(prog, 2, 0);  // u_depth_mode: plain (the multi-draw variant has none)
    for (const core::DrawItem& d : plan.draws) {
      if (!wanted(d)) continue;
      gl.ProgramUniformMatrix4fv(prog, 0, 1, GL_FALSE, glm::value_ptr(d.model_view));
      meshes.draw(d.mesh);
    }
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
