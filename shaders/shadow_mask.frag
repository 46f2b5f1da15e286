#version 450 core
// The deferred sun shadow mask (backend_modern/shadow_mask_pass.hpp). Every number comes from
// core::ShadowPlan (core/shadows/shadow_plan.hpp); this file only evaluates it.
// 1. The view position from the depth pre-pass and the inverse projection.
// 2. The cascade: the first whose far split lies beyond the pixel's view depth (none: lit).
// 3. Receiver-plane depth bias (Isidoro, GDC 2006): from the screen derivatives of the shadow
//    coordinate (u, v, z), the receiver's depth slope dz/d(u, v) in the map; each PCF tap
//    compares against the plane's depth at the tap, minus a bias for the texel quantisation,
//    (|dz/du| + |dz/dv|) * texel, clamped to [min, max]. Where a pixel quad straddles two
//    cascades (the derivatives mix two maps) or the derivatives are degenerate, the cascade's
//    static bias is used with no slope.
// 4. The filter (core/shadows/pcf_pattern.hpp), every tap a hardware 2x2 compare (linear
//    sampler2DArrayShadow). TL_GRID 1, the grid: 4x4 taps 1 texel apart weighted by the separable
//    Gaussian of core::ShadowPlan::pcf_weights; the 4 corner taps are taken first, and where they
//    agree fully the other 12 are skipped. TL_GRID 0, rotated: the 4 taps of
//    ShadowPlan::pcf_taps, rotated by the pixel's angle in the 4x4 tile, equally weighted; the
//    bilateral filter after this pass removes the noise. Either way, where the first taps
//    disagree (a penumbra, or a quad across two surfaces) the slope is taken again from the
//    pixel's own surface and the taps are retaken with it, in a second draw (TL_RETAKE).
// TL_RETAKE (a define): 0 the first look, which writes the first taps and marks in its depth
// target the pixels whose taps disagree; 1 the retake, drawn with a depth test that passes only
// those. Apart, the retake's few pixels run without the whole screen: a SIMD rasteriser that
// masks lanes (llvmpipe) ran the branch for every pixel, and a GPU gets the penumbra in full
// waves.
// TL_GRID (a define, one program a filter): 1 the grid, 0 the rotated taps. Chosen when the
// program is built so that a pixel runs only its own filter's taps: a uniform branch would
// run both on a SIMD rasteriser that masks lanes (llvmpipe).
#ifndef TL_GRID
#define TL_GRID 0
#endif
#ifndef TL_RETAKE
#define TL_RETAKE 0
#endif
layout(binding = 0) uniform sampler2D u_depth;               // window depth of the pre-pass
layout(binding = 1) uniform sampler2DArrayShadow u_shadow;  // one layer per cascade

layout(location = 0) uniform mat4 u_inverse_projection;
layout(location = 1) uniform int u_cascades;
layout(location = 2) uniform float u_texel;  // 1 / resolution
layout(location = 3) uniform vec4 u_pcf_weights;
layout(location = 4) uniform float u_far_split[8];
layout(location = 12) uniform vec3 u_bias[8];  // min, max, static (the map's depth units)
layout(location = 20) uniform mat4 u_view_to_shadow[8];
layout(location = 29) uniform vec2 u_pcf_taps[4];    // texels, before rotation
layout(location = 33) uniform float u_pcf_tile[16];  // radians, row-major 4x4

// Written to g and a (colour mask): g 1 lit, 0 shadowed; a the linear view depth the bilateral
// filter tests (1e30: background), as ssao.frag writes it, for frames without SSAO.
layout(location = 0) out vec4 o_mask;

// The step in shadow coordinates to the next pixel along `axis`, taken on the side that lies on
// the pixel's own surface: window depth is affine in screen space across a plane, so the side
// whose second difference is smaller is the same plane. The quad derivatives cannot tell: at a
// crease (a wall standing on the floor) or a silhouette the 2x2 quad spans two surfaces, and the
// slope it gives makes the taps compare against neither (acne along the crease).
float depth_at(ivec2 pix, vec2 size) {
  return texelFetch(u_depth, clamp(pix, ivec2(0), ivec2(size) - 1), 0).r;
}

// The view position at an in-range pixel whose depth is already fetched.
vec3 view_from(ivec2 pix, float d, vec2 size) {
  vec4 v = u_inverse_projection * vec4((vec2(pix) + 0.5) / size * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
  return v.xyz / v.w;
}

// d0: the pixel's own depth. Four fetches an axis: the neighbour's depth serves its position too.
vec3 surface_step(ivec2 pix, float d0, ivec2 axis, vec3 s, vec2 size, int ci) {
  ivec2 top = ivec2(size) - 1;
  ivec2 qp = clamp(pix + axis, ivec2(0), top), qm = clamp(pix - axis, ivec2(0), top);
  float p1 = texelFetch(u_depth, qp, 0).r, m1 = texelFetch(u_depth, qm, 0).r;
  float p2 = depth_at(pix + 2 * axis, size), m2 = depth_at(pix - 2 * axis, size);
  bool forward = abs(p2 - 2.0 * p1 + d0) <= abs(m2 - 2.0 * m1 + d0);
  vec3 q = forward ? view_from(qp, p1, size) : view_from(qm, m1, size);
  vec3 sq = (u_view_to_shadow[ci] * vec4(q, 1.0)).xyz;
  return forward ? sq - s : s - sq;
}

// The bias for the texel quantisation under `slope`; a slope too steep to trust (a depth edge)
// is held to the maximum bias.
float slope_bias(inout vec2 slope, vec3 b) {
  float per_texel = (abs(slope.x) + abs(slope.y)) * u_texel;
  if (per_texel > b.y) slope *= b.y / per_texel;
  return clamp(b.x + (abs(slope.x) + abs(slope.y)) * u_texel, b.x, b.y);
}

// Receiver-plane slope dz/d(u, v) from two steps in shadow coordinates (0 where degenerate).
bool plane_slope(vec3 dx, vec3 dy, out vec2 slope) {
  float det = dx.x * dy.y - dx.y * dy.x;
  slope = vec2(0.0);
  if (abs(det) <= 1e-12) return false;
  slope = vec2(dy.y * dx.z - dx.y * dy.z, dx.x * dy.z - dy.x * dx.z) / det;
  return true;
}

float tap(vec3 s, int ci, vec2 slope, float bias, vec2 o) {
  return texture(u_shadow, vec4(s.xy + o, float(ci), s.z + dot(slope, o) - bias));
}

// The first look: the grid's 4 corners, or the whole rotated set. Where all four agree fully
// (lit or shadowed, most pixels), the grid's 12 others cannot change the answer except for a
// caster thinner than 2 texels between them.
float first_taps(vec3 s, int ci, vec2 slope, float bias, mat2 rot) {
  float sum = 0.0;
  for (int k = 0; k < 4; ++k) {
#if TL_GRID
    vec2 o = vec2((k & 1) != 0 ? 1.5 : -1.5, (k & 2) != 0 ? 1.5 : -1.5);
#else
    vec2 o = rot * u_pcf_taps[k];
#endif
    sum += tap(s, ci, slope, bias, o * u_texel);
  }
  return sum * 0.25;
}

float grid_taps(vec3 s, int ci, vec2 slope, float bias) {
  float sum = 0.0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      vec2 o = vec2(float(i) - 1.5, float(j) - 1.5) * u_texel;
      sum += u_pcf_weights[i] * u_pcf_weights[j] * tap(s, ci, slope, bias, o);
    }
  }
  return sum;
}

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(u_depth, 0));
  float d = texelFetch(u_depth, pix, 0).r;
  vec4 v = u_inverse_projection * vec4(gl_FragCoord.xy / size * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
  vec3 pos = v.xyz / v.w;
  float z = -pos.z;
  int c = u_cascades;
  for (int i = u_cascades - 1; i >= 0; --i) {
    if (z <= u_far_split[i]) c = i;
  }
  int ci = min(c, max(u_cascades - 1, 0));
  vec3 s = (u_view_to_shadow[ci] * vec4(pos, 1.0)).xyz;
  // Derivatives in uniform control flow: every pixel of the quad runs this.
  vec3 dx = dFdx(s), dy = dFdy(s);
  float fc = float(c);
  bool border = abs(dFdx(fc)) + abs(dFdy(fc)) > 0.0;
  vec3 b = u_bias[ci];
  vec2 slope = vec2(0.0);
  float bias = b.z;
  if (!border && plane_slope(dx, dy, slope)) bias = slope_bias(slope, b);
  float a = u_pcf_tile[(pix.y & 3) * 4 + (pix.x & 3)];
  mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
#if TL_RETAKE
  // Only pixels the first look marked reach here: the depth test against its marks skips every
  // other block before the shader runs.
  vec2 own;
  if (plane_slope(surface_step(pix, d, ivec2(1, 0), s, size, ci),
                  surface_step(pix, d, ivec2(0, 1), s, size, ci), own)) {
    slope = own;
    bias = slope_bias(slope, b);
  }
#if TL_GRID
  float lit = grid_taps(s, ci, slope, bias);
#else
  float lit = first_taps(s, ci, slope, bias, rot);
#endif
  o_mask = vec4(lit, lit, lit, z);  // g only (colour mask): a is the first look's
#else
  float lit = 1.0;  // the sky, and beyond the last cascade
  bool penumbra = false;
  if (d < 1.0 && c < u_cascades) {
    lit = first_taps(s, ci, slope, bias, rot);
    penumbra = lit > 0.0 && lit < 1.0;
  }
  // The mark the retake's depth test reads: 0 where the first taps disagree.
  gl_FragDepth = penumbra ? 0.0 : 1.0;
  o_mask = vec4(lit, lit, lit, d < 1.0 ? z : 1e30);
#endif
}
