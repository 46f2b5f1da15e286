#version 450 core
// vo's depth layers in one texel (core::SsaoPlan::back_faces), linear view depths: r, the front
// surface (1e30: background); g, the nearest back face behind it (1e30: none); b, the
// second front layer (1e30: none, or not asked for). Read once a sample by shaders/ssao.frag,
// where the depth textures took a fetch and a conversion each a sample.
// TL_SECOND_FRONT 1 (core::SsaoPlan::second_front): b is the nearest front face behind the first
// surface, and both layers come from one RG32F texture (shaders/depth_back_and_second_front.frag):
// u_back.r the back face, u_second.g the second front face.
#ifndef TL_SECOND_FRONT
#define TL_SECOND_FRONT 0
#endif
layout(binding = 0) uniform sampler2D u_depth;  // window depth of the pre-pass
layout(binding = 2) uniform sampler2D u_back;   // window depth of the back-face pass
layout(binding = 4) uniform sampler2D u_second;  // window depth of the second front layer

layout(location = 0) uniform mat4 u_projection;

layout(location = 0) out vec4 o_layers;

float linear_depth(float d) {
  if (d >= 1.0) return 1e30;
  float ndc = 2.0 * d - 1.0;  // invert the GL perspective depth
  return u_projection[3][2] / (ndc + u_projection[2][2]);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float zs = linear_depth(texelFetch(u_depth, p, 0).r);
  float zb = linear_depth(texelFetch(u_back, p, 0).r);
  zb = zb > zs && zb < 1e29 ? zb : 1e30;
  float zf = 1e30;
#if TL_SECOND_FRONT
  zf = linear_depth(texelFetch(u_second, p, 0).g);
#endif
  o_layers = vec4(zs, zb, zf, 0.0);
}
