#include "backend_modern/forward_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

// Uniform locations fixed by layout(location) in forward.vert / forward.frag.
enum : GLint {
  kModelView = 0,
  kProjection = 1,
  kNormalView = 2,
  kAlbedo = 3,
  kSunDir = 4,
  kSunRadiance = 5,
  kExposure = 6,
  kUseVolumes = 7,
  kSh = 8,
  kDark = 17,
  kUseAo = 21,
  kUseTexture = 22,
  kUseShadow = 23,
  kDropStrength = 24,
};

}  // namespace

ForwardPass::~ForwardPass() {
  d_.gl.DeleteProgram(color_only_);
  d_.gl.DeleteProgram(with_aovs_);
}

core::Status ForwardPass::init() {
  auto a = build_program(d_, "forward.vert", "forward.frag", "#define TL_AOVS 0\n");
  if (!a) return a.error();
  color_only_ = *a;
  auto b = build_program(d_, "forward.vert", "forward.frag", "#define TL_AOVS 1\n");
  if (!b) return b.error();
  with_aovs_ = *b;
  return {};
}

void ForwardPass::draw(const core::FramePlan& plan, const MeshCache& meshes,
                       const TextureCache& textures, RenderTargets& targets, GLuint volume_keep,
                       GLuint ao, bool with_aovs) {
  auto& gl = d_.gl;
  const GLuint prog = with_aovs ? with_aovs_ : color_only_;
  d_.begin_pass({.framebuffer = targets.fbo(), .width = plan.width, .height = plan.height,
                 .depth_test = true});
  targets.select(with_aovs);
  targets.clear(with_aovs);
  gl.UseProgram(prog);
  gl.ProgramUniformMatrix4fv(prog, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniform3fv(prog, kSunDir, 1, glm::value_ptr(plan.sun_dir_view));
  gl.ProgramUniform3fv(prog, kSunRadiance, 1, glm::value_ptr(plan.sun_radiance));
  gl.ProgramUniform1f(prog, kExposure, plan.exposure);
  gl.ProgramUniform3fv(prog, kSh, 9, glm::value_ptr(plan.light_poly_view[0]));
  gl.ProgramUniform3fv(prog, kDark, 4, glm::value_ptr(plan.dark_poly_view[0]));
  gl.ProgramUniform1i(prog, kUseVolumes, volume_keep != 0);
  gl.BindTextureUnit(1, volume_keep);
  gl.ProgramUniform1i(prog, kUseAo, ao != 0);
  gl.BindTextureUnit(2, ao);
  gl.ProgramUniform1i(prog, kUseShadow, shadow_ != 0);
  gl.ProgramUniform1f(prog, kDropStrength,
                      plan.drop_shadow.enabled ? plan.drop_shadow.strength : 0.0f);
  gl.BindTextureUnit(4, shadow_);
  for (size_t i = 0; i < plan.draws.size(); ++i) {
    const core::DrawItem& d = plan.draws[i];
    if (!d.main_visible || (visible_ && !(*visible_)[i])) continue;  // culled in core / queried
    const GpuMesh& m = meshes.at(d.mesh);
    gl.ProgramUniformMatrix4fv(prog, kModelView, 1, GL_FALSE, glm::value_ptr(d.model_view));
    gl.ProgramUniformMatrix3fv(prog, kNormalView, 1, GL_FALSE, glm::value_ptr(d.normal_view));
    gl.ProgramUniform3fv(prog, kAlbedo, 1, glm::value_ptr(d.albedo));
    gl.ProgramUniform1i(prog, kUseTexture, d.texture >= 0);
    gl.BindTextureUnit(3, d.texture >= 0 ? textures.at(d.texture) : 0);
    gl.BindVertexArray(m.vao);
    gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  }
  gl.BindVertexArray(0);
  gl.BindTextureUnit(1, 0);
  gl.BindTextureUnit(2, 0);
  gl.BindTextureUnit(3, 0);
  gl.BindTextureUnit(4, 0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
