#include "backend_modern/depth_prepass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace modern {

DepthPrepass::~DepthPrepass() {
  d_.gl.DeleteProgram(program_);
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteTextures(1, &depth_);
}

core::Result<bool> DepthPrepass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  return true;
}

void DepthPrepass::ensure(int width, int height) {
  if (fbo_ && width == width_ && height == height_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &depth_);
  gl.CreateTextures(GL_TEXTURE_2D, 1, &depth_);
  gl.TextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width, height);
  gl.TextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.CreateFramebuffers(1, &fbo_);
  gl.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  gl.NamedFramebufferDrawBuffer(fbo_, GL_NONE);
  width_ = width;
  height_ = height;
}

void DepthPrepass::draw(const core::FramePlan& plan, const MeshCache& meshes) {
  ensure(plan.width, plan.height);
  auto& gl = d_.gl;
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const float one = 1.0f;
  gl.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
  gl.Viewport(0, 0, plan.width, plan.height);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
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

}  // namespace modern
