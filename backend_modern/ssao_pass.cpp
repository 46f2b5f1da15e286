#include "backend_modern/ssao_pass.hpp"

#include <algorithm>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"
#include "core/ssao/ssao_plan.hpp"

namespace twinlight::modern {
namespace {

// Uniform locations fixed by layout(location) in ssao.frag and bilateral.frag.
enum : GLint {
  kProjection = 0,
  kRadius = 1,
  kPixelsPerUnit = 2,
  kMaxRadiusPx = 3,
  kPairs = 4,
  kTileSize = 5,
  kGrid = 6,
  kPoints = 8,
  kWeights = 25,
  kTile = 42,
  kBall = 106,
  kSliceAngles = 122,  // ssao_horizon.frag
  kStepRadii = 126,
  kSlices = 134,
  kSteps = 135,
  kConnect = 136,  // ssao.frag
  kStratumPairs = 138,
  kStrata = 140,
};
enum : GLint { kDirection = 1, kThreshold = 2, kBilateralWeights = 3 };  // bilateral.frag

// The defines of the ssao.frag program that evaluates `s` (the dense reference with
// `reference`); back_faces only where this frame has the back-face layer.
std::string estimator_defines(const core::SsaoPlan& s, bool reference, bool back_faces) {
  auto line = [](const char* name, bool on) {
    return std::string("#define ") + name + (on ? " 1\n" : " 0\n");
  };
  if (s.method == core::SsaoMethod::kPoints) return line("TL_POINTS", true);
  return line("TL_REFERENCE", reference) + line("TL_BACK_FACES", back_faces) +
         line("TL_STRATA", s.stratum_pairs > 0) +
         line("TL_CONNECT", s.connect > 0.0f) +
         line("TL_SECOND_FRONT", back_faces && s.second_front);
}

}  // namespace

SsaoPass::~SsaoPass() {
  auto& gl = d_.gl;
  for (const auto& [defines, p] : estimators_) gl.DeleteProgram(p);
  for (GLuint p : {horizon_, bilateral_, layers_, layers_second_}) gl.DeleteProgram(p);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteFramebuffers(1, &layers_fbo_);
  gl.DeleteTextures(1, &layers_tex_);
  gl.DeleteFramebuffers(kTargets, fbo_);
  gl.DeleteTextures(kTargets, tex_);
}

core::Status SsaoPass::init() {
  // The estimators every default plan uses are built here, so that a shader that does not
  // compile fails init; other combinations of the plan's switches are built when first asked.
  for (core::SsaoMethod m : {core::SsaoMethod::kVolumetric, core::SsaoMethod::kVolumetricPlain,
                             core::SsaoMethod::kPoints}) {
    const core::SsaoPlan s = core::plan_ssao(m, false, 1.0f, glm::mat4(1.0f), 1);
    for (bool reference : {false, true}) {
      auto p = estimator(s, reference, s.back_faces);
      if (!p) return p.error();
    }
  }
  auto hor = build_program(d_, "fullscreen.vert", "ssao_horizon.frag", "");
  if (!hor) return hor.error();
  horizon_ = *hor;
  auto bil = build_program(d_, "fullscreen.vert", "bilateral.frag", "");
  if (!bil) return bil.error();
  bilateral_ = *bil;
  auto lay = build_program(d_, "fullscreen.vert", "depth_layers.frag", "");
  if (!lay) return lay.error();
  layers_ = *lay;
  auto lsf = build_program(d_, "fullscreen.vert", "depth_layers.frag", "#define TL_SECOND_FRONT 1\n");
  if (!lsf) return lsf.error();
  layers_second_ = *lsf;
  d_.gl.CreateVertexArrays(1, &vao_);  // the full-screen triangle needs no attribute
  return {};
}

core::Result<GLuint> SsaoPass::estimator(const core::SsaoPlan& s, bool reference,
                                         bool back_faces) {
  const std::string defines = estimator_defines(s, reference, back_faces);
  if (auto it = estimators_.find(defines); it != estimators_.end()) return it->second;
  auto p = build_program(d_, "fullscreen.vert", "ssao.frag", defines);
  if (!p) return p.error();
  estimators_.emplace(defines, *p);
  return *p;
}

void SsaoPass::ensure(int width, int height) {
  if (tex_[0] && width == width_ && height == height_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(kTargets, fbo_);
  gl.DeleteTextures(kTargets, tex_);
  gl.DeleteFramebuffers(1, &layers_fbo_);
  gl.DeleteTextures(1, &layers_tex_);
  layers_tex_ = d_.create_texture({.format = GL_RGBA32F, .width = width, .height = height});
  layers_fbo_ = d_.create_framebuffer(layers_tex_, false);
  for (int i = 0; i < kTargets; ++i) {
    // Half floats hold the three terms in [0, 1] to 1/2048 and the view depth the filter
    // compares to 1/2048 of itself (its threshold, 1/20 of it, is 100 times coarser): half the
    // bytes a tap of the 32-bit target fetched. The dense reference, a measuring stick, keeps
    // full floats.
    const GLenum format = i == kReference ? GL_RGBA32F : GL_RGBA16F;
    tex_[i] = d_.create_texture(
        {.format = format, .width = width, .height = height, .filter = GL_LINEAR});
    fbo_[i] = d_.create_framebuffer(tex_[i], false);
  }
  width_ = width;
  height_ = height;
}

void SsaoPass::estimate(GLuint prog, const core::FramePlan& plan, GLuint depth, int target) {
  auto& gl = d_.gl;
  const core::SsaoPlan& s = plan.ssao;
  d_.begin_pass({.framebuffer = fbo_[target], .width = plan.width, .height = plan.height, .cull = GL_NONE});
  gl.BindVertexArray(vao_);
  gl.UseProgram(prog);
  gl.BindTextureUnit(0, depth);
  gl.ProgramUniformMatrix4fv(prog, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.ProgramUniform1f(prog, kRadius, s.radius);
  gl.ProgramUniform1f(prog, kPixelsPerUnit, s.pixels_per_unit);
  gl.ProgramUniform1f(prog, kMaxRadiusPx, s.max_radius_px);
  gl.ProgramUniform1i(prog, kTileSize, s.tile_size);
  if (prog != horizon_) {  // ssao.frag's variants; ssao_horizon.frag declares none of these
    gl.ProgramUniform1i(prog, kPairs, int(s.points.size() / 2));
    gl.ProgramUniform1i(prog, kStratumPairs, s.stratum_pairs);
    gl.ProgramUniform1i(prog, kGrid, s.reference_grid);
    gl.ProgramUniform1f(prog, kConnect, s.connect);
  }
  if (packed_) gl.BindTextureUnit(3, layers_tex_);
  if (!s.points.empty()) {
    gl.ProgramUniform2fv(prog, kPoints, GLsizei(std::min<size_t>(s.points.size(), 17)),
                         glm::value_ptr(s.points[0]));
    gl.ProgramUniform1fv(prog, kWeights, GLsizei(std::min<size_t>(s.weights.size(), 17)),
                         s.weights.data());
  }
  if (!s.strata.empty()) {
    gl.ProgramUniform2fv(prog, kStrata, GLsizei(std::min<size_t>(s.strata.size(), 64)),
                         glm::value_ptr(s.strata[0]));
  }
  gl.ProgramUniform1fv(prog, kTile, GLsizei(std::min<size_t>(s.tile_angles.size(), 64)),
                       s.tile_angles.data());
  if (!s.ball_points.empty()) {
    gl.ProgramUniform3fv(prog, kBall, GLsizei(std::min<size_t>(s.ball_points.size(), 16)),
                         glm::value_ptr(s.ball_points[0]));
  }
  if (!s.slice_angles.empty()) {
    const auto slices = GLsizei(std::min<size_t>(s.slice_angles.size(), 4));
    const auto steps = GLsizei(std::min<size_t>(s.step_radii.size(), 8));
    gl.ProgramUniform1fv(prog, kSliceAngles, slices, s.slice_angles.data());
    gl.ProgramUniform1fv(prog, kStepRadii, steps, s.step_radii.data());
    gl.ProgramUniform1i(prog, kSlices, slices);
    gl.ProgramUniform1i(prog, kSteps, steps);
  }
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void SsaoPass::pack_layers(const core::FramePlan& plan, GLuint depth) {
  auto& gl = d_.gl;
  d_.begin_pass({.framebuffer = layers_fbo_, .width = plan.width, .height = plan.height, .cull = GL_NONE});
  gl.BindVertexArray(vao_);
  const GLuint prog = second_ ? layers_second_ : layers_;
  gl.UseProgram(prog);
  gl.BindTextureUnit(0, depth);
  gl.BindTextureUnit(2, back_);
  if (second_) gl.BindTextureUnit(4, second_);
  gl.ProgramUniformMatrix4fv(prog, kProjection, 1, GL_FALSE, glm::value_ptr(plan.projection));
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void SsaoPass::filter(const core::FramePlan& plan, int from, int to, glm::vec2 direction) {
  auto& gl = d_.gl;
  d_.begin_pass({.framebuffer = fbo_[to], .width = plan.width, .height = plan.height, .cull = GL_NONE});
  gl.BindVertexArray(vao_);
  gl.UseProgram(bilateral_);
  gl.BindTextureUnit(0, tex_[from]);
  gl.ProgramUniform2f(bilateral_, kDirection, direction.x, direction.y);
  gl.ProgramUniform1f(bilateral_, kThreshold, plan.ssao.depth_threshold);
  gl.ProgramUniform1fv(bilateral_, kBilateralWeights, 5, core::kBilateralWeights);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void SsaoPass::draw(const core::FramePlan& plan, GLuint depth, core::Frame* frame, bool time_passes,
                    const std::function<void(GLuint)>& write_shadows) {
  ensure(plan.width, plan.height);
  auto& gl = d_.gl;
  // Only the back-face estimator reads two layers a sample; packing them pays for itself there.
  packed_ = plan.ssao.method != core::SsaoMethod::kOff && plan.ssao.back_faces && back_ != 0;
  if (plan.ssao.method == core::SsaoMethod::kOff) {
    // A plane's AO; both shadows lit; the depth the shadow mask pass writes into a.
    const float none[4] = {0.5f, 1.0f, 1.0f, 1.0f};
    gl.ClearNamedFramebufferfv(fbo_[kRaw], GL_COLOR, 0, none);
  } else {
    PassTimer t(d_, frame, core::Pass::kSsao, time_passes);
    const core::SsaoMethod m = plan.ssao.method;
    if (packed_) pack_layers(plan, depth);
    if (m == core::SsaoMethod::kHorizon) {
      estimate(horizon_, plan, depth, kRaw);
    } else if (auto p = estimator(plan.ssao, false, packed_)) {
      estimate(*p, plan, depth, kRaw);
    } else {
      d_.record(p.error().message);
    }
  }
  if (write_shadows) write_shadows(fbo_[kRaw]);
  {
    PassTimer t(d_, frame, core::Pass::kBilateral, time_passes);
    filter(plan, kRaw, kPing, {1, 0});
    filter(plan, kPing, kFiltered, {0, 1});
  }
  if (plan.ssao.reference) {
    PassTimer t(d_, frame, core::Pass::kSsaoReference, time_passes);
    if (auto p = estimator(plan.ssao, true, packed_))
      estimate(*p, plan, depth, kReference);
    else
      d_.record(p.error().message);
  }
  gl.BindVertexArray(0);
  gl.BindTextureUnit(0, 0);
  gl.BindTextureUnit(1, 0);
  gl.BindTextureUnit(2, 0);
  gl.BindTextureUnit(3, 0);
  gl.UseProgram(0);
}

}  // namespace twinlight::modern
