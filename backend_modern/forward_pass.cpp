#include "backend_modern/forward_pass.hpp"

#include <string>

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
  d_.gl.DeleteProgram(multi_[0]);
  d_.gl.DeleteProgram(multi_[1]);
}

core::Status ForwardPass::init() {
  auto a = build_program(d_, "forward.vert", "forward.frag", "#define TL_AOVS 0\n");
  if (!a) return a.error();
  color_only_ = *a;
  auto b = build_program(d_, "forward.vert", "forward.frag", "#define TL_AOVS 1\n");
  if (!b) return b.error();
  with_aovs_ = *b;
  for (int aovs = 0; aovs < 2; ++aovs) {
    auto m = build_program(d_, "forward.vert", "forward.frag",
                           "#define TL_AOVS " + std::to_string(aovs) + "\n#define TL_MULTI_DRAW 1\n");
    if (!m) return m.error();
    multi_[aovs] = *m;
  }
  return {};
}

void ForwardPass::draw(const core::FramePlan& plan, const MeshCache& meshes, DrawStream& stream,
                       const TextureCache& textures, RenderTargets& targets, GLuint volume_keep,
                       GLuint ao, bool with_aovs) {
  auto& gl = d_.gl;
  const bool multi = plan.submission == core::Submission::kMultiDraw;
  const GLuint prog = multi ? multi_[with_aovs] : with_aovs ? with_aovs_ : color_only_;
  // Over the pre-pass's depth each pixel passes for its nearest surface only, so it is shaded
  // once (both vertex shaders' gl_Position is invariant: the same depths, bit for bit).
  const bool prefilled = targets.depth_prefilled();
  d_.begin_pass({.framebuffer = targets.fbo(),
                 .width = plan.width,
                 .height = plan.height,
                 .depth_test = true,
                 .depth_func = GLenum(prefilled ? GL_LEQUAL : GL_LESS),
                 .depth_write = !prefilled});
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
  gl.BindVertexArray(meshes.vao());
  if (multi) {
    draw_multi(plan, meshes, stream, textures);
  } else {
    draw_each(plan, meshes, textures, prog);
  }
  gl.BindVertexArray(0);
  gl.BindTextureUnit(1, 0);
  gl.BindTextureUnit(2, 0);
  gl.BindTextureUnit(3, 0);
  gl.BindTextureUnit(4, 0);
  gl.UseProgram(0);
}

bool ForwardPass::drawn(const core::FramePlan& plan, size_t i) const {
  return plan.draws[i].main_visible && (!visible_ || (*visible_)[i]);  // culled in core / queried
}

void ForwardPass::draw_each(const core::FramePlan& plan, const MeshCache& meshes,
                            const TextureCache& textures, GLuint prog) {
  auto& gl = d_.gl;
  for (size_t i = 0; i < plan.draws.size(); ++i) {
    if (!drawn(plan, i)) continue;
    const core::DrawItem& d = plan.draws[i];
    gl.ProgramUniformMatrix4fv(prog, kModelView, 1, GL_FALSE, glm::value_ptr(d.model_view));
    gl.ProgramUniformMatrix3fv(prog, kNormalView, 1, GL_FALSE, glm::value_ptr(d.normal_view));
    gl.ProgramUniform3fv(prog, kAlbedo, 1, glm::value_ptr(d.albedo));
    gl.ProgramUniform1i(prog, kUseTexture, d.texture >= 0);
    gl.BindTextureUnit(3, d.texture >= 0 ? textures.at(d.texture) : 0);
    meshes.draw(d.mesh);
  }
}

void ForwardPass::prepare(const core::FramePlan& plan, const MeshCache& meshes,
                          DrawStream& stream, StagedCopies copies) {
  // A call for each run of draws that share a texture, in plan order: grouping all of one
  // texture together would let coplanar surfaces of two groups tie otherwise than a call per
  // object does (measured: a few pixels of the textured test scene).
  slots_.clear();
  runs_.clear();
  for (size_t i = 0; i < plan.draws.size(); ++i) {
    if (!drawn(plan, i)) continue;
    if (runs_.empty() || plan.draws[i].texture != runs_.back().texture)
      runs_.push_back({plan.draws[i].texture, slots_.size(), 0});
    ++runs_.back().count;
    slots_.push_back(int(i));
  }
  stream.stage(plan, meshes, slots_, copies);
  prepared_ = true;
}

void ForwardPass::draw_multi(const core::FramePlan& plan, const MeshCache& meshes,
                             DrawStream& stream, const TextureCache& textures) {
  if (!prepared_) prepare(plan, meshes, stream);
  prepared_ = false;
  for (const Run& r : runs_) {
    d_.gl.BindTextureUnit(3, r.texture >= 0 ? textures.at(r.texture) : 0);
    stream.draw_staged(r.first, r.count);
  }
}

}  // namespace twinlight::modern
