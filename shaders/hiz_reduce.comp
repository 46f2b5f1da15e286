#version 450 core
// One level of the Hi-Z pyramid: each texel the farthest depth of the 2x2 texels below it. Level 0
// reads the pre-pass depth (TL_FROM_DEPTH), the others the level beneath. Reads past the source's
// edge clamp to it, so a texel holds the farthest depth of exactly the pixels it covers. The
// levels lie one after another in a storage buffer, rows first: a mip chain fetched with a
// different level in each invocation read the wrong texels on llvmpipe.
#ifndef TL_FROM_DEPTH
#define TL_FROM_DEPTH 0
#endif
layout(local_size_x = 8, local_size_y = 8) in;

layout(std430, binding = 0) buffer Pyramid { float hiz[]; };
#if TL_FROM_DEPTH
layout(binding = 0) uniform sampler2D u_depth;
#endif
layout(location = 0) uniform ivec2 u_size;       // this level's texels
layout(location = 1) uniform uint u_offset;      // its first texel in the buffer
layout(location = 2) uniform ivec2 u_below_size;  // the level beneath (not read from depth)
layout(location = 3) uniform uint u_below_offset;

float source(ivec2 p) {
#if TL_FROM_DEPTH
  return texelFetch(u_depth, min(p, textureSize(u_depth, 0) - 1), 0).r;
#else
  const ivec2 q = min(p, u_below_size - 1);
  return hiz[u_below_offset + uint(q.y * u_below_size.x + q.x)];
#endif
}

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, u_size))) return;
  const ivec2 s = 2 * p;
  const float d = max(max(source(s), source(s + ivec2(1, 0))),
                      max(source(s + ivec2(0, 1)), source(s + ivec2(1, 1))));
  hiz[u_offset + uint(p.y * u_size.x + p.x)] = d;
}
