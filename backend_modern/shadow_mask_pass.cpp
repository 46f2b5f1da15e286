#include "backend_modern/shadow_mask_pass.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "backend_modern/program.hpp"

namespace twinlight::modern {
namespace {

// Uniform locations fixed by layout(location) in shadow_mask.frag.
enum : GLint {
  kInverseProjection = 0,
  kCascades = 1,
  kTexel = 2,
  kPcfWeights = 3,
  kFarSplit = 4,
  kBias = 12,
  kViewToShadow = 20,
  kPcfTaps = 29,
  kPcfTile = 33,
};

}  // namespace

ShadowMaskPass::~ShadowMaskPass() {
  for (auto& row : programs_)
    for (GLuint p : row) d_.gl.DeleteProgram(p);
  d_.gl.DeleteFramebuffers(1, &fbo_);
  d_.gl.DeleteTextures(1, &marks_);
  d_.gl.DeleteVertexArrays(1, &vao_);
}

core::Status ShadowMaskPass::init() {
  for (int retake = 0; retake < 2; ++retake) {
    for (int grid = 0; grid < 2; ++grid) {
      auto p = build_program(d_, "fullscreen.vert", "shadow_mask.frag",
                             "#define TL_GRID " + std::to_string(grid) + "\n#define TL_RETAKE " +
                                 std::to_string(retake) + "\n");
      if (!p) return p.error();
      programs_[retake][grid] = *p;
    }
  }
  d_.gl.CreateVertexArrays(1, &vao_);
  return {};
}

void ShadowMaskPass::ensure(GLuint target, int width, int height) {
  if (fbo_ && target == target_ && width == width_ && height == height_) return;
  auto& gl = d_.gl;
  gl.DeleteFramebuffers(1, &fbo_);
  gl.DeleteTextures(1, &marks_);
  marks_ = d_.create_texture({.format = GL_DEPTH_COMPONENT16, .width = width, .height = height});
  gl.CreateFramebuffers(1, &fbo_);
  gl.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, target, 0);
  gl.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, marks_, 0);
  if (gl.CheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    d_.record("the shadow mask's framebuffer is incomplete");
  target_ = target;
  width_ = width;
  height_ = height;
}

void ShadowMaskPass::draw(const core::FramePlan& plan, GLuint depth, GLuint shadow_array,
                          GLuint target, core::Frame* frame, bool time_passes) {
  PassTimer t(d_, frame, core::Pass::kShadowMask, time_passes);
  ensure(target, plan.width, plan.height);
  auto& gl = d_.gl;
  const int grid = plan.shadows.filter == core::ShadowFilter::kGrid ? 1 : 0;
  const GLuint programs[2] = {programs_[0][grid], programs_[1][grid]};  // first look, retake
  set_uniforms(programs, plan);
  // The first look writes every pixel (g: shadow, a: depth) and its mark: depth 0 where its taps
  // disagree, 1 elsewhere. The full-screen triangle lies at depth 0.5, so the retake's GL_GREATER
  // passes the marked pixels only, and writes g alone.
  PassState state{.framebuffer = fbo_,
                  .width = plan.width,
                  .height = plan.height,
                  .depth_test = true,
                  .depth_func = GL_ALWAYS,
                  .cull = GL_NONE,
                  .color_mask = {GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE}};
  gl.BindTextureUnit(0, depth);
  gl.BindTextureUnit(1, shadow_array);
  gl.BindVertexArray(vao_);
  for (int retake = 0; retake < 2; ++retake) {
    if (retake) {
      state.depth_func = GL_GREATER;
      state.depth_write = false;
      state.color_mask[3] = GL_FALSE;
    }
    d_.begin_pass(state);
    gl.UseProgram(programs[retake]);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  gl.BindVertexArray(0);
  gl.BindTextureUnit(0, 0);
  gl.BindTextureUnit(1, 0);
  gl.UseProgram(0);
}

void ShadowMaskPass::set_uniforms(const GLuint programs[2], const core::FramePlan& plan) {
  const core::ShadowPlan& s = plan.shadows;
  auto& gl = d_.gl;
  const int n = std::min<int>(int(s.cascades.size()), core::kMaxCascades);
  std::vector<float> far_split(n);
  std::vector<glm::vec3> bias(n);
  std::vector<glm::mat4> to_shadow(n);
  for (int c = 0; c < n; ++c) {
    far_split[c] = s.cascades[c].far_split;
    bias[c] = {s.cascades[c].bias_min, s.cascades[c].bias_max, s.cascades[c].static_bias};
    to_shadow[c] = s.cascades[c].view_to_shadow;
  }
  for (int k = 0; k < 2; ++k) {
    const GLuint program = programs[k];
    gl.ProgramUniformMatrix4fv(program, kInverseProjection, 1, GL_FALSE,
                               glm::value_ptr(plan.inverse_projection));
    gl.ProgramUniform1i(program, kCascades, n);
    gl.ProgramUniform1f(program, kTexel, 1.0f / float(s.resolution));
    gl.ProgramUniform4fv(program, kPcfWeights, 1, s.pcf_weights.data());
    gl.ProgramUniform2fv(program, kPcfTaps, GLsizei(s.pcf_taps.size()),
                         glm::value_ptr(s.pcf_taps[0]));
    gl.ProgramUniform1fv(program, kPcfTile, GLsizei(s.pcf_tile.size()), s.pcf_tile.data());
    if (n > 0) {
      gl.ProgramUniform1fv(program, kFarSplit, n, far_split.data());
      gl.ProgramUniform3fv(program, kBias, n, glm::value_ptr(bias[0]));
      gl.ProgramUniformMatrix4fv(program, kViewToShadow, n, GL_FALSE,
                                 glm::value_ptr(to_shadow[0]));
    }
  }
}

}  // namespace twinlight::modern
