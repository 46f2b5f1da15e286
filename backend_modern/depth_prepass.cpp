#include "backend_modern/depth_prepass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {

DepthPrepass::~DepthPrepass() {
  d_.gl.DeleteProgram(program_);
  d_.gl.DeleteProgram(multi_);
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteTextures(1, &depth_);
  d_.gl.DeleteFramebuffers(1, &back_fbo_);
  d_.gl.DeleteTextures(1, &back_);
}

core::Status DepthPrepass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  auto m = build_program(d_, "depth.vert", "depth.frag", "#define TL_MULTI_DRAW 1\n");
  if (!m) return m.error();
  multi_ = *m;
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
  width_ = width;
  height_ = height;
}

void DepthPrepass::draw(const core::FramePlan& plan, const MeshCache& meshes,
                        DrawStream& stream) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, stream, fbo_, GL_BACK);
}

void DepthPrepass::draw_back(const core::FramePlan& plan, const MeshCache& meshes,
                             DrawStream& stream) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, stream, back_fbo_, GL_FRONT);
}

void DepthPrepass::draw_layer(const core::FramePlan& plan, const MeshCache& meshes,
                              DrawStream& stream, GLuint fbo, GLenum cull) {
  auto& gl = d_.gl;
  d_.begin_pass({.framebuffer = fbo,
                 .width = plan.width,
                 .height = plan.height,
                 .depth_test = true,
                 .cull = cull});
  const float one = 1.0f;
  gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
  const bool multi = plan.submission == core::Submission::kMultiDraw;
  const GLuint prog = multi ? multi_ : program_;
  gl.UseProgram(prog);
  gl.ProgramUniformMatrix4fv(prog, 1, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.BindVertexArray(meshes.vao());
  if (multi) {
    slots_.clear();
    for (size_t i = 0; i < plan.draws.size(); ++i) {
      if (plan.draws[i].main_visible) slots_.push_back(int(i));  // main-camera culling (core)
    }
    stream.draw(plan, meshes, slots_);
  } else {
    gl.ProgramUniform1i(prog, 2, 0);  // u_depth_mode: plain (the multi-draw variant has none)
    for (const core::DrawItem& d : plan.draws) {
      if (!d.main_visible) continue;  // main-camera culling (core)
      gl.ProgramUniformMatrix4fv(prog, 0, 1, GL_FALSE, glm::value_ptr(d.model_view));
      meshes.draw(d.mesh);
    }
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
