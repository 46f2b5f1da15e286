#include "backend_legacy/pcf_taps.hpp"

#include <algorithm>

#include "backend_legacy/combiners.hpp"

namespace twinlight::legacy {
namespace {

// Sun-map bias along R, in texels of its world size turned into depth units (on top of the
// polygon offset the map was rendered with).
constexpr float kSunBiasTexels = 1.0f;

float sun_r_bias(const core::LegacyShadowPlan& s) {
  return kSunBiasTexels * s.texel_world / std::max(s.depth_range, 1e-6f);
}

// RGB and alpha alike: INTERPOLATE(texture, previous, constant alpha = weight); with
// Into::kAlpha, RGB passes the previous unit's through.
void running_mean(Gl14Device& d, float weight, PcfInto into) {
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
  if (into == PcfInto::kAlpha) pass_previous_rgb(d);
}

// The first tap: its compare in alpha (and in RGB unless Into::kAlpha).
void first_tap(Gl14Device& d, PcfInto into) {
  auto& gl = d.gl;
  if (into == PcfInto::kRgbAndAlpha) {
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    return;
  }
  gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.TexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
  gl.TexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
  pass_previous_rgb(d);
}

}  // namespace

int bind_pcf_taps(Gl14Device& d, const core::FramePlan& plan, const ShadowMaps& maps,
                  int first_unit, PcfInto into) {
  const core::LegacyShadowPlan& s = plan.legacy_shadow;
  if (!s.enabled) return 0;
  const int taps = int(s.tap_planes.size());
  for (int k = 0; k < taps; ++k) {
    bind_shadow_lookup(d, first_unit + k, maps.sun(), s.tap_planes[k], sun_r_bias(s));
    d.gl.ActiveTexture(GL_TEXTURE0 + first_unit + k);
    if (k == 0) {
      first_tap(d, into);
    } else {
      running_mean(d, 1.0f / float(k + 1), into);
    }
  }
  d.gl.ActiveTexture(GL_TEXTURE0);
  return taps;
}

void unbind_pcf_taps(Gl14Device& d, int taps, int first_unit) {
  for (int k = first_unit + taps - 1; k >= first_unit; --k) {
    unbind_shadow_lookup(d, k);
    d.gl.ActiveTexture(GL_TEXTURE0 + k);
    d.gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    d.gl.TexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    d.gl.TexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);  // PcfInto::kAlpha moved it
  }
  d.gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace twinlight::legacy
