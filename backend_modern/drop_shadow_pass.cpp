#include "backend_modern/drop_shadow_pass.hpp"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

enum : GLint { kModelView = 0, kProjection = 1 };                    // depth.vert
enum : GLint { kInverseProjection = 0, kViewToBox = 1, kBias = 2 };  // drop_shadow.frag
enum : GLint { kBoxModelView = 8, kBoxProjection = 9 };              // drop_shadow_box.vert

}  // namespace

DropShadowPass::~DropShadowPass() {
  auto& gl = d_.gl;
  gl.DeleteProgram(depth_program_);
  gl.DeleteProgram(mask_program_);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &tex_);
}

core::Status DropShadowPass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  depth_program_ = *p;
  auto m = build_program(d_, "drop_shadow_box.vert", "drop_shadow.frag", "");
  if (!m) return m.error();
  mask_program_ = *m;
  d_.gl.CreateVertexArrays(1, &vao_);
  return {};
}

void DropShadowPass::ensure(int resolution) {
  if (tex_ && resolution == resolution_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &tex_);
  // One nearest compare (no PCF); outside the map, the border's 0: no caster.
  tex_ = d_.create_texture({.format = GL_DEPTH_COMPONENT32F,
                            .width = resolution,
                            .height = resolution,
                            .wrap = GL_CLAMP_TO_BORDER});
  fbo_ = d_.create_framebuffer(tex_, true);
  resolution_ = resolution;
}

void DropShadowPass::draw_map(const core::FramePlan& plan, const MeshCache& meshes,
                              core::Frame* frame, bool time_passes) {
  PassTimer t(d_, frame, core::Pass::kDropShadow, time_passes);
  const core::DropShadowPlan& p = plan.drop_shadow;
  ensure(p.resolution);
  auto& gl = d_.gl;
  const float none = 0.0f;  // greatest depth wins: 0 = no caster under the texel
  // GL_GREATER: the caster's lowest surface under each texel.
  d_.begin_pass({.framebuffer = fbo_,
                 .width = p.resolution,
                 .height = p.resolution,
                 .depth_test = true,
                 .depth_func = GL_GREATER,
                 .cull = GL_NONE});
  gl.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &none);
  gl.UseProgram(depth_program_);
  gl.ProgramUniformMatrix4fv(depth_program_, kProjection, 1, GL_FALSE,
                             glm::value_ptr(p.box.world_to_box));
  gl.ProgramUniformMatrix4fv(depth_program_, kModelView, 1, GL_FALSE,
                             glm::value_ptr(p.caster_model));
  gl.BindVertexArray(meshes.vao());
  meshes.draw(p.caster_mesh);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

void DropShadowPass::draw_mask(const core::FramePlan& plan, GLuint depth, GLuint target,
                               core::Frame* frame, bool time_passes) {
  PassTimer t(d_, frame, core::Pass::kDropShadow, time_passes);
  const core::DropShadowPlan& p = plan.drop_shadow;
  auto& gl = d_.gl;
  // The box's back faces: one fragment for each pixel whose surface may lie inside it. The box's
  // clip space is mirrored (its y is world -Z), so which winding faces away follows the sign.
  const bool mirrored = glm::determinant(glm::mat3(p.box_model_view)) < 0.0f;
  d_.begin_pass({.framebuffer = target,
                 .width = plan.width,
                 .height = plan.height,
                 .cull = mirrored ? GLenum(GL_BACK) : GLenum(GL_FRONT),
                 .depth_clamp = true,
                 .color_mask = {GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE}});  // b: the drop shadow
  gl.UseProgram(mask_program_);
  gl.ProgramUniformMatrix4fv(mask_program_, kBoxModelView, 1, GL_FALSE,
                             glm::value_ptr(p.box_model_view));
  gl.ProgramUniformMatrix4fv(mask_program_, kBoxProjection, 1, GL_FALSE,
                             glm::value_ptr(plan.projection));
  gl.BindTextureUnit(0, depth);
  gl.BindTextureUnit(1, tex_);
  gl.ProgramUniformMatrix4fv(mask_program_, kInverseProjection, 1, GL_FALSE,
                             glm::value_ptr(plan.inverse_projection));
  gl.ProgramUniformMatrix4fv(mask_program_, kViewToBox, 1, GL_FALSE, glm::value_ptr(p.view_to_box));
  gl.ProgramUniform1f(mask_program_, kBias,
                      p.depth_bias / std::max(p.box.top_y - p.box.bottom_y, 1e-6f));
  gl.BindVertexArray(vao_);
  gl.DrawArrays(GL_TRIANGLES, 0, 36);
  gl.BindVertexArray(0);
  gl.BindTextureUnit(0, 0);
  gl.BindTextureUnit(1, 0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
