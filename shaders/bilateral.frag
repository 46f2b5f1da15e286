#version 450 core
// The 5x5 cross-bilateral filter, one separable direction per pass, on the AO/shadow target
// (r: AO, g: the world shadow mask, b: the drop shadow, a: the pixel's linear view depth, which
// the SSAO and shadow-mask passes write). Gaussian weights (sigma 1) from core::kBilateralWeights;
// a tap whose view depth differs from the centre's by more than u_threshold * z0 is rejected and
// the weights renormalised. One fetch a tap: its three terms and its depth come together (the
// talk could not fit depth and three terms in 32 bits; a half-float RGBA target holds them in 64),
// 5 fetches a pass where the depth texture beside the terms took 8.
layout(binding = 0) uniform sampler2D u_input;

layout(location = 1) uniform vec2 u_direction;  // (1, 0) or (0, 1)
layout(location = 2) uniform float u_threshold;
layout(location = 3) uniform float u_weights[5];

layout(location = 0) out vec4 o_filtered;

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_input, 0) - 1;
  vec4 c0 = texelFetch(u_input, pix, 0);
  float z0 = c0.a;
  vec3 sum = c0.rgb * u_weights[2];
  float total = u_weights[2];
  for (int k = -2; k <= 2; ++k) {
    if (k == 0) continue;
    vec4 c = texelFetch(u_input, clamp(pix + ivec2(u_direction) * k, ivec2(0), last), 0);
    if (abs(c.a - z0) < u_threshold * z0) {
      sum += c.rgb * u_weights[2 + k];
      total += u_weights[2 + k];
    }
  }
  o_filtered = vec4(sum / total, z0);
}
