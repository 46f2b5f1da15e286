#include "backend_modern/drop_shadow_pass.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace modern {
namespace {

enum : GLint { kModelView = 0, kProjection = 1 };                    // depth.vert
enum : GLint { kInverseProjection = 0, kViewToBox = 1, kBias = 2 };  // drop_shadow.frag

}  // namespace

DropShadowPass::~DropShadowPass() {
  auto& gl = d_.gl;
  gl.DeleteProgram(depth_program_);
  gl.DeleteProgram(mask_program_);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &tex_);
}

core::Result<bool> DropShadowPass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  depth_program_ = *p;
  auto m = build_program(d_, "fullscreen.vert", "drop_shadow.frag", "");
  if (!m) return m.error();
  mask_program_ = *m;
  d_.gl.CreateVertexArrays(1, &vao_);
  return true;
}

void DropShadowPass::ensure(int resolution) {
  if (tex_ && resolution == resolution_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &tex_);
  gl.CreateTextures(GL_TEXTURE_2D, 1, &tex_);
  gl.TextureStorage2D(tex_, 1, GL_DEPTH_COMPONENT32F, resolution, resolution);
  gl.TextureParameteri(tex_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // one compare: no PCF
  gl.TextureParameteri(tex_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TextureParameteri(tex_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.TextureParameteri(tex_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {0.0f, 0.0f, 0.0f, 0.0f};  // no caster
  gl.TextureParameterfv(tex_, GL_TEXTURE_BORDER_COLOR, border);
  gl.CreateFramebuffers(1, &fbo_);
  gl.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, tex_, 0);
  gl.NamedFramebufferDrawBuffer(fbo_, GL_NONE);
  resolution_ = resolution;
}

void DropShadowPass::draw_map(const core::FramePlan& plan, const MeshCache& meshes,
                              core::Frame* frame, bool time_passes) {
  PassTimer t(d_, frame, "drop_shadow", time_passes);
  const core::DropShadowPlan& p = plan.drop_shadow;
  ensure(p.resolution);
  auto& gl = d_.gl;
  const float none = 0.0f;  // greatest depth wins: 0 = no caster under the texel
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &none);
  gl.Viewport(0, 0, p.resolution, p.resolution);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);  // the caster's lowest surface under each texel
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_CULL_FACE);
  gl.UseProgram(depth_program_);
  gl.ProgramUniformMatrix4fv(depth_program_, kProjection, 1, GL_FALSE,
                             glm::value_ptr(p.box.world_to_box));
  gl.ProgramUniformMatrix4fv(depth_program_, kModelView, 1, GL_FALSE,
                             glm::value_ptr(p.caster_model));
  const GpuMesh& m = meshes.at(p.caster_mesh);
  gl.BindVertexArray(m.vao);
  gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.DepthFunc(GL_LESS);
  gl.Enable(GL_CULL_FACE);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void DropShadowPass::draw_mask(const core::FramePlan& plan, GLuint depth, core::Frame* frame,
                               bool time_passes) {
  PassTimer t(d_, frame, "drop_shadow", time_passes);
  const core::DropShadowPlan& p = plan.drop_shadow;
  auto& gl = d_.gl;
  gl.Viewport(0, 0, plan.width, plan.height);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_CULL_FACE);
  gl.ColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);  // b: the drop shadow
  gl.UseProgram(mask_program_);
  gl.BindTextureUnit(0, depth);
  gl.BindTextureUnit(1, tex_);
  gl.ProgramUniformMatrix4fv(mask_program_, kInverseProjection, 1, GL_FALSE,
                             glm::value_ptr(plan.inverse_projection));
  gl.ProgramUniformMatrix4fv(mask_program_, kViewToBox, 1, GL_FALSE, glm::value_ptr(p.view_to_box));
  gl.ProgramUniform1f(mask_program_, kBias,
                      p.depth_bias / std::max(p.box.top_y - p.box.bottom_y, 1e-6f));
  gl.BindVertexArray(vao_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
  gl.BindTextureUnit(0, 0);
  gl.BindTextureUnit(1, 0);
  gl.UseProgram(0);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

}  // namespace modern
