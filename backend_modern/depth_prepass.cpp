#include "backend_modern/depth_prepass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {

DepthPrepass::~DepthPrepass() {
  d_.gl.DeleteProgram(program_);
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteTextures(1, &depth_);
  d_.gl.DeleteFramebuffers(1, &back_fbo_);
  d_.gl.DeleteTextures(1, &back_);
}

core::Status DepthPrepass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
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

void DepthPrepass::draw(const core::FramePlan& plan, const MeshCache& meshes) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, fbo_, GL_BACK);
}

void DepthPrepass::draw_back(const core::FramePlan& plan, const MeshCache& meshes) {
  ensure(plan.width, plan.height);
  draw_layer(plan, meshes, back_fbo_, GL_FRONT);
}

void DepthPrepass::draw_layer(const core::FramePlan& plan, const MeshCache& meshes, GLuint fbo,
                              GLenum cull) {
  auto& gl = d_.gl;
  d_.begin_pass({.framebuffer = fbo,
                 .width = plan.width,
                 .height = plan.height,
                 .depth_test = true,
                 .cull = cull});
  const float one = 1.0f;
  gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
  gl.UseProgram(program_);
  gl.ProgramUniformMatrix4fv(program_, 1, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniform1i(program_, 2, 0);  // u_depth_mode: plain
  for (const core::DrawItem& d : plan.draws) {
    if (!d.main_visible) continue;  // main-camera culling (core)
    const GpuMesh& m = meshes.at(d.mesh);
    gl.ProgramUniformMatrix4fv(program_, 0, 1, GL_FALSE, glm::value_ptr(d.model_view));
    gl.BindVertexArray(m.vao);
    gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
