// ssao_pass.hpp: line-integral SSAO (shaders/ssao.frag) from the pre-pass depth into a
// three-channel target (r: AO; g and b, the world and drop shadows, written by their passes), then the shared 5x5 cross-bilateral
// filter (shaders/bilateral.frag, two separable passes). With plan.ssao.reference it also fills
// ao_reference, the same estimator over a dense grid of lines.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "backend_modern/gl_device.hpp"
#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/plan/frame_plan.hpp"

namespace twinlight::modern {

class SsaoPass {
 public:
  explicit SsaoPass(GlDevice& d) : d_(d) {}
  ~SsaoPass();
  core::Status init();
  // Fills ao_raw (and ao_reference when planned), then filters into filtered(). Between the two,
  // `write_shadows` draws into the raw target's shadow channels (g: world shadow, b: drop
  // shadow) into the framebuffer it is given, so the filter runs over AO and shadows at once.
  // With SSAO off the raw target is cleared to (0.5, 1, 1, 1) and only the shadows are drawn.
  void draw(const core::FramePlan& plan, GLuint depth_texture, core::Frame* frame, bool time_passes,
            const std::function<void(GLuint target)>& write_shadows = {});
  // The back-face depth layer for this frame (SsaoPlan::back_faces), or 0.
  void set_back_depth(GLuint texture) { back_ = texture; }
  // The second front layer for this frame (SsaoPlan::second_front), or 0.
  void set_second_front(GLuint texture) { second_ = texture; }
  GLuint raw() const { return tex_[kRaw]; }
  GLuint filtered() const { return tex_[kFiltered]; }
  GLuint reference() const { return tex_[kReference]; }

 private:
  enum { kRaw, kPing, kFiltered, kReference, kTargets };
  void ensure(int width, int height);
  void estimate(GLuint program, const core::FramePlan& plan, GLuint depth, int target);
  void filter(const core::FramePlan& plan, int from, int to, glm::vec2 direction);
  // Both depth layers, linear, into layers_tex_ (shaders/depth_layers.frag): one fetch a sample.
  void pack_layers(const core::FramePlan& plan, GLuint depth);
  GlDevice& d_;
  // The ssao.frag program for `s`'s switches (built the first time a combination is asked for).
  core::Result<GLuint> estimator(const core::SsaoPlan& s, bool reference, bool back_faces);
  std::map<std::string, GLuint> estimators_;  // by their defines
  GLuint horizon_ = 0, bilateral_ = 0, layers_ = 0, vao_ = 0;
  GLuint back_ = 0, second_ = 0, layers_second_ = 0;
  GLuint layers_tex_ = 0, layers_fbo_ = 0;
  bool packed_ = false;  // this frame's estimates read layers_tex_
  GLuint tex_[kTargets] = {}, fbo_[kTargets] = {};
  int width_ = 0, height_ = 0;
};

}  // namespace twinlight::modern
