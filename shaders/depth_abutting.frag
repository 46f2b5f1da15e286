#version 450 core
// The abutting layer (core::SsaoPlan::abutting_gap): front faces that begin behind the first
// object seen at this pixel, before its nearest back face or within the gap behind it. There the
// solid goes on: a wall standing on the floor, two walls meeting at a corner, the merged parts of
// one mesh. Their faces touch, so the nearest back face (the wall's underside) is not where matter
// ends; shaders/depth_layers.frag then takes the interval as open.
// depth.vert (TL_SHIFT) draws every vertex the gap nearer, and the pass tests that depth against
// the back-face layer without writing it: the early test drops everything beyond the gap, which on
// a SIMD rasteriser skips the shader there, and this shader drops the first object's own face.
layout(binding = 0) uniform sampler2D u_depth;  // window depth of the pre-pass

layout(location = 0) out float o_abutting;

void main() {
  // Drawn the gap nearer: behind the front surface by more than the gap.
  if (gl_FragCoord.z <= texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r) discard;
  o_abutting = 1.0;
}
