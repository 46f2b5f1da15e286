#include "backend_modern/volume_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"
#include "core/base/mesh_builder.hpp"

namespace twinlight::modern {
namespace {

// Uniform locations fixed by layout(location) in volume.vert / volume.frag.
enum : GLint {
  kProxyModelView = 0,
  kProjection = 1,
  kInverseProjection = 2,
  kViewToVolume = 3,
  kShape = 4,
  kFalloffStart = 5,
  kViewport = 6
};

}  // namespace

VolumePass::~VolumePass() {
  auto& gl = d_.gl;
  for (Proxy* p : {&ball_, &cube_}) {
    gl.DeleteVertexArrays(1, &p->vao);
    gl.DeleteBuffers(1, &p->vbo);
    gl.DeleteBuffers(1, &p->ibo);
  }
  gl.DeleteProgram(program_);
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &keep_);
}

VolumePass::Proxy VolumePass::upload(const core::Mesh& mesh) {
  auto& gl = d_.gl;
  Proxy p;
  gl.CreateBuffers(1, &p.vbo);
  gl.NamedBufferStorage(p.vbo, GLsizeiptr(mesh.positions.size() * sizeof(glm::vec3)),
                        mesh.positions.data(), 0);
  gl.CreateBuffers(1, &p.ibo);
  gl.NamedBufferStorage(p.ibo, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                        mesh.indices.data(), 0);
  gl.CreateVertexArrays(1, &p.vao);
  gl.VertexArrayVertexBuffer(p.vao, 0, p.vbo, 0, sizeof(glm::vec3));
  gl.VertexArrayElementBuffer(p.vao, p.ibo);
  gl.EnableVertexArrayAttrib(p.vao, 0);
  gl.VertexArrayAttribFormat(p.vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(p.vao, 0, 0);
  p.count = GLsizei(mesh.indices.size());
  return p;
}

core::Status VolumePass::init() {
  auto p = build_program(d_, "volume.vert", "volume.frag", "");
  if (!p) return p.error();
  program_ = *p;
  // A coarse ball (16 x 10, inscribed: scale_bias >= 1.05 covers its flats) and the unit cube.
  ball_ = upload(core::make_uv_sphere(1.0f, 16, 10));
  cube_ = upload(core::make_box(glm::vec3(2.0f)));
  return {};
}

void VolumePass::ensure(int width, int height) {
  if (fbo_ && width == width_ && height == height_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &keep_);
  keep_ = d_.create_texture({.format = GL_R32F, .width = width, .height = height});
  fbo_ = d_.create_framebuffer(keep_, false);
  width_ = width;
  height_ = height;
}

void VolumePass::draw(const core::FramePlan& plan, GLuint depth_texture) {
  ensure(plan.width, plan.height);
  auto& gl = d_.gl;
  // Back faces: one fragment per pixel, camera inside or out; keep *= 1 - b.
  d_.begin_pass({.framebuffer = fbo_,
                 .width = plan.width,
                 .height = plan.height,
                 .cull = GL_FRONT,
                 .blend = true,
                 .blend_src = GL_ZERO,
                 .blend_dst = GL_SRC_COLOR});
  const float one[4] = {1, 1, 1, 1};
  gl.ClearNamedFramebufferfv(fbo_, GL_COLOR, 0, one);
  gl.UseProgram(program_);
  gl.BindTextureUnit(0, depth_texture);
  gl.ProgramUniformMatrix4fv(program_, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniformMatrix4fv(program_, kInverseProjection, 1, GL_FALSE,
                             glm::value_ptr(plan.inverse_projection));
  gl.ProgramUniform2f(program_, kViewport, float(plan.width), float(plan.height));
  for (const core::PlannedVolume& v : plan.volumes) {
    const Proxy& p = v.shape == 0 ? ball_ : cube_;
    gl.ProgramUniformMatrix4fv(program_, kProxyModelView, 1, GL_FALSE,
                               glm::value_ptr(v.proxy_model_view));
    gl.ProgramUniformMatrix4fv(program_, kViewToVolume, 1, GL_FALSE,
                               glm::value_ptr(v.view_to_volume));
    gl.ProgramUniform1i(program_, kShape, v.shape);
    gl.ProgramUniform1f(program_, kFalloffStart, v.falloff_start);
    gl.BindVertexArray(p.vao);
    gl.DrawElements(GL_TRIANGLES, p.count, GL_UNSIGNED_INT, nullptr);
  }
  gl.BindVertexArray(0);
  gl.BindTextureUnit(0, 0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
