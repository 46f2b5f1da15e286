#include "backend_modern/shadow_cascade_pass.hpp"

#include <span>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

// Uniform locations fixed by layout(location) in depth.vert.
enum : GLint { kModelView = 0, kProjection = 1, kDepthMode = 2 };
enum : GLint { kPlain = 0, kVertexClamp = 1, kCookie = 2 };


}  // namespace

ShadowCascadePass::~ShadowCascadePass() {
  release();
  d_.gl.DeleteProgram(program_);
  d_.gl.DeleteProgram(multi_);
}

core::Status ShadowCascadePass::init() {
  auto p = build_program(d_, "depth.vert", "depth.frag", "");
  if (!p) return p.error();
  program_ = *p;
  auto m = build_program(d_, "depth.vert", "depth.frag", "#define TL_MULTI_DRAW 1\n#define TL_WORLD 1\n");
  if (!m) return m.error();
  multi_ = *m;
  return {};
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
  // Hardware 2x2 compare per tap; outside a cascade's square the border is the far plane, so a
  // lookup there reads lit.
  tex_ = d_.create_texture({.format = GL_DEPTH_COMPONENT32F,
                            .width = resolution,
                            .height = resolution,
                            .layers = layers,
                            .filter = GL_LINEAR,
                            .wrap = GL_CLAMP_TO_BORDER,
                            .border = {1.0f, 1.0f, 1.0f, 1.0f},
                            .depth_compare = true});
  for (int i = 0; i < layers; ++i) fbo_[i] = d_.create_framebuffer(tex_, true, i);
  resolution_ = resolution;
  layers_ = layers;
}

void ShadowCascadePass::draw(const core::FramePlan& plan, const MeshCache& meshes,
                             DrawStream& stream, core::Frame* frame, bool time_passes) {
  const core::ShadowPlan& s = plan.shadows;
  ensure(s.resolution, int(s.cascades.size()));
  auto& gl = d_.gl;
  // Pancaking: per fragment by depth clamp, or per vertex in depth.vert (core::Pancake).
  const bool vertex_clamp = s.pancake == core::Pancake::kVertex;
  const bool multi = plan.submission == core::Submission::kMultiDraw;
  const GLuint prog = multi ? multi_ : program_;
  gl.UseProgram(prog);
  gl.BindVertexArray(meshes.vao());
  if (multi) {
    // Cookies are flattened per draw in depth.vert, from the per-draw buffer.
    gl.ProgramUniform1i(prog, kDepthMode, vertex_clamp ? kVertexClamp : kPlain);
  }
  const float one = 1.0f;
  for (size_t c = 0; c < s.cascades.size(); ++c) {
    PassTimer t(d_, frame, core::shadow_cascade_pass(int(c)), time_passes);
    const core::ShadowCascadePlan& k = s.cascades[c];
    // Solids by their front faces (the same depth), then the rest by both: open meshes cast
    // from either side, and the bias is the receiver's.
    const std::span<const int> casters(k.casters);
    const size_t one_sided = size_t(k.front_faces_only);
    const auto begin = [&](GLenum cull) {
      d_.begin_pass({.framebuffer = fbo_[c],
                     .width = s.resolution,
                     .height = s.resolution,
                     .depth_test = true,
                     .cull = cull,
                     .depth_clamp = !vertex_clamp});
    };
    begin(GL_BACK);
    gl.ClearNamedFramebufferfv(fbo_[c], GL_DEPTH, 0, &one);
    gl.ProgramUniformMatrix4fv(prog, kProjection, 1, GL_FALSE, glm::value_ptr(k.view_projection));
    for (const auto& [part, cull] : {std::pair{casters.first(one_sided), GLenum(GL_BACK)},
                                     std::pair{casters.subspan(one_sided), GLenum(GL_NONE)}}) {
      if (part.empty()) continue;
      if (cull == GL_NONE) begin(GL_NONE);
      if (multi) {
        stream.draw(plan, meshes, part);
        continue;
      }
      for (int i : part) {
        const core::DrawItem& d = plan.draws[i];
        gl.ProgramUniformMatrix4fv(prog, kModelView, 1, GL_FALSE, glm::value_ptr(d.model));
        gl.ProgramUniform1i(prog, kDepthMode,
                            d.shadow_cookie ? kCookie
                            : vertex_clamp  ? kVertexClamp
                                            : kPlain);
        meshes.draw(d.mesh);
      }
    }
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
