#include "backend_modern/shadow_cascade_pass.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace modern {
namespace {

// Uniform locations fixed by layout(location) in depth.vert.
enum : GLint { kModelView = 0, kProjection = 1, kDepthMode = 2 };
enum : GLint { kPlain = 0, kVertexClamp = 1, kCookie = 2 };

const char* const kPassNames[core::kMaxCascades] = {
    "shadow_cascade_1", "shadow_cascade_2", "shadow_cascade_3", "shadow_cascade_4",
    "shadow_cascade_5", "shadow_cascade_6", "shadow_cascade_7", "shadow_cascade_8"};

}  // namespace

ShadowCascadePass::~ShadowCascadePass() {
  release();
  d_.gl.DeleteProgram(program_);
}

core::Result<bool> ShadowCascadePass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  return true;
}

void ShadowCascadePass::release() {
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(core::kMaxCascades, fbo_);
  gl.DeleteTextures(1, &tex_);
  for (GLuint& f : fbo_) f = 0;
  tex_ = 0;
}

void ShadowCascadePass::ensure(int resolution, int layers) {
  if (tex_ && resolution == resolution_ && layers == layers_) return;
  release();
  auto& gl = d_.gl;
  gl.CreateTextures(GL_TEXTURE_2D_ARRAY, 1, &tex_);
  gl.TextureStorage3D(tex_, 1, GL_DEPTH_COMPONENT32F, resolution, resolution, layers);
  gl.TextureParameteri(tex_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(tex_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(tex_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl.TextureParameteri(tex_, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  // Outside a cascade's square: the far plane, so a lookup there reads lit.
  gl.TextureParameteri(tex_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.TextureParameteri(tex_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  gl.TextureParameterfv(tex_, GL_TEXTURE_BORDER_COLOR, border);
  gl.CreateFramebuffers(layers, fbo_);
  for (int i = 0; i < layers; ++i) {
    gl.NamedFramebufferTextureLayer(fbo_[i], GL_DEPTH_ATTACHMENT, tex_, 0, i);
    gl.NamedFramebufferDrawBuffer(fbo_[i], GL_NONE);
  }
  resolution_ = resolution;
  layers_ = layers;
}

void ShadowCascadePass::draw(const core::FramePlan& plan, const MeshCache& meshes,
                             core::Frame* frame, bool time_passes) {
  const core::ShadowPlan& s = plan.shadows;
  ensure(s.resolution, int(s.cascades.size()));
  auto& gl = d_.gl;
  gl.Viewport(0, 0, s.resolution, s.resolution);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  // Pancaking: per fragment by depth clamp, or per vertex in depth.vert (core::Pancake).
  const bool vertex_clamp = s.pancake == core::Pancake::kVertex;
  if (!vertex_clamp) gl.Enable(GL_DEPTH_CLAMP);
  gl.Disable(GL_CULL_FACE);  // both faces: open meshes cast too; the bias is the receiver's
  gl.UseProgram(program_);
  const float one = 1.0f;
  for (size_t c = 0; c < s.cascades.size(); ++c) {
    PassTimer t(d_, frame, kPassNames[c], time_passes);
    const core::ShadowCascadePlan& k = s.cascades[c];
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_[c]);
    gl.ClearNamedFramebufferfv(fbo_[c], GL_DEPTH, 0, &one);
    gl.ProgramUniformMatrix4fv(program_, kProjection, 1, GL_FALSE,
                               glm::value_ptr(k.view_projection));
    for (int i : k.casters) {
      const core::DrawItem& d = plan.draws[i];
      const GpuMesh& m = meshes.at(d.mesh);
      gl.ProgramUniformMatrix4fv(program_, kModelView, 1, GL_FALSE, glm::value_ptr(d.model));
      gl.ProgramUniform1i(program_, kDepthMode,
                          d.shadow_cookie ? kCookie
                          : vertex_clamp  ? kVertexClamp
                                          : kPlain);
      gl.BindVertexArray(m.vao);
      gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
    }
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.Disable(GL_DEPTH_CLAMP);
  gl.Enable(GL_CULL_FACE);
}

}  // namespace modern
