#include "backend_legacy/pcf_taps.hpp"

#include <algorithm>

namespace twinlight::legacy {
namespace {

// Sun-map bias along R, in texels of its world size turned into depth units (on top of the
// polygon offset the map was rendered with).
constexpr float kSunBiasTexels = 1.0f;

float sun_r_bias(const core::LegacyShadowPlan& s) {
  return kSunBiasTexels * s.texel_world / std::max(s.depth_range, 1e-6f);
}

// RGB and alpha alike: INTERPOLATE(texture, previous, constant alpha = weight).
void running_mean(Gl14Device& d, float weight) {
  auto& gl = d.gl;
  const float c[4] = {0.0f, 0.0f, 0.0f, weight};
  gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  for (GLenum combine : {GL_COMBINE_RGB, GL_COMBINE_ALPHA})
    gl.TexEnvi(GL_TEXTURE_ENV, combine, GL_INTERPOLATE);
  const GLenum rgb[3] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
  const GLenum alpha[3] = {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
  const GLenum sources[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  const GLenum rgb_op[3] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
  const GLenum alpha_op[3] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
  for (int i = 0; i < 3; ++i) {
    gl.TexEnvi(GL_TEXTURE_ENV, rgb[i], sources[i]);
    gl.TexEnvi(GL_TEXTURE_ENV, alpha[i], sources[i]);
    gl.TexEnvi(GL_TEXTURE_ENV, rgb_op[i], i == 2 ? GL_SRC_ALPHA : GL_SRC_COLOR);
    gl.TexEnvi(GL_TEXTURE_ENV, alpha_op[i], GL_SRC_ALPHA);
  }
}

}  // namespace

int bind_pcf_taps(Gl14Device& d, const core::FramePlan& plan, const ShadowMaps& maps) {
  const core::LegacyShadowPlan& s = plan.legacy_shadow;
  if (!s.enabled) return 0;
  const int taps = int(s.tap_planes.size());
  for (int k = 0; k < taps; ++k) {
    bind_shadow_lookup(d, k, maps.sun(), s.tap_planes[k], sun_r_bias(s));
    if (k == 0) {
      d.gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    } else {
      running_mean(d, 1.0f / float(k + 1));
    }
  }
  d.gl.ActiveTexture(GL_TEXTURE0);
  return taps;
}

void unbind_pcf_taps(Gl14Device& d, int taps) {
  for (int k = taps - 1; k >= 0; --k) {
    unbind_shadow_lookup(d, k);
    d.gl.ActiveTexture(GL_TEXTURE0 + k);
    d.gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    d.gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
  }
  d.gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace twinlight::legacy
