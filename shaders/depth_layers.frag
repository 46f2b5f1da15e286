#version 450 core
// vo's two depth layers in one texel (core::SsaoPlan::back_faces): r, the linear view depth of
// the front surface (1e30: background); g, that of the nearest back face behind it (1e30: none).
// Read once a sample by shaders/ssao.frag, where the two depth textures took two fetches and two
// conversions a sample.
// TL_ABUTTING 1 (core::SsaoPlan::abutting_gap): where another solid's front face begins before the
// first one ends (shaders/depth_abutting.frag marked the pixel), the back face is no end.
#ifndef TL_ABUTTING
#define TL_ABUTTING 0
#endif
layout(binding = 0) uniform sampler2D u_depth;  // window depth of the pre-pass
layout(binding = 2) uniform sampler2D u_back;   // window depth of the back-face pass
layout(binding = 4) uniform sampler2D u_abutting;  // the abutting layer's mark (0: none)

layout(location = 0) uniform mat4 u_projection;

layout(location = 0) out vec2 o_layers;

float linear_depth(float d) {
  if (d >= 1.0) return 1e30;
  float ndc = 2.0 * d - 1.0;  // invert the GL perspective depth
  return u_projection[3][2] / (ndc + u_projection[2][2]);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float zs = linear_depth(texelFetch(u_depth, p, 0).r);
  float zb = linear_depth(texelFetch(u_back, p, 0).r);
#if TL_ABUTTING
  if (texelFetch(u_abutting, p, 0).r > 0.5) zb = 1e30;
#endif
  o_layers = vec2(zs, zb > zs && zb < 1e29 ? zb : 1e30);
}
