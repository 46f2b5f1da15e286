#version 450 core
// Line-integral SSAO with paired samples (the talk's volumetric obscurance). Every constant comes
// from core::SsaoPlan (core/ssao/ssao_plan.hpp, which states the estimator); this file only evaluates it.
// TL_REFERENCE 1 builds ao_reference instead: the same estimator over a dense G x G grid of lines,
// chord-weighted, grid point (i, j) paired with its mirror (G-1-i, G-1-j), no rotation.
#ifndef TL_REFERENCE
#define TL_REFERENCE 0
#endif
// TL_POINTS 1 builds the classic rival: 16 points in the sphere (core::SsaoPlan::ball_points),
// each fully occluded when the depth buffer's surface lies in front of it.
#ifndef TL_POINTS
#define TL_POINTS 0
#endif
// The plan's switches are defines too, one program a combination (backend_modern/ssao_pass.cpp
// builds each the first time a plan asks for it): a SIMD rasteriser that masks lanes (llvmpipe)
// runs both sides of a branch on a uniform, so a run-time switch cost every pixel the path it
// did not take.
// TL_BACK_FACES 1 (core::SsaoPlan::back_faces): the occupied interval ends at the nearest back
// face; the depth layers come from u_layers, linear, in one fetch a sample.
// TL_SECOND_FRONT 1 (core::SsaoPlan::second_front): every line on the screen is measured, occupied
// from the second front layer on as well; only a line off the screen takes the pair rule.
// TL_STRATA 1 (core::SsaoPlan::stratum_pairs > 0),
// TL_CONNECT 1 (core::SsaoPlan::connect > 0): see pair_value, main and line_share.
#ifndef TL_BACK_FACES
#define TL_BACK_FACES 0
#endif
#ifndef TL_SECOND_FRONT
#define TL_SECOND_FRONT 0
#endif
#ifndef TL_STRATA
#define TL_STRATA 0
#endif
#ifndef TL_CONNECT
#define TL_CONNECT 0
#endif
layout(binding = 0) uniform sampler2D u_depth;  // window depth of the pre-pass
layout(binding = 3) uniform sampler2D u_layers;  // every layer, linear, one texel (depth_layers.frag)

layout(location = 0) uniform mat4 u_projection;
layout(location = 1) uniform float u_radius;
layout(location = 2) uniform float u_pixels_per_unit;
layout(location = 3) uniform float u_max_radius_px;
layout(location = 4) uniform int u_pairs;
layout(location = 5) uniform int u_tile_size;
layout(location = 6) uniform int u_grid;
layout(location = 8) uniform vec2 u_points[17];
layout(location = 25) uniform float u_weights[17];
layout(location = 42) uniform float u_tile[64];
layout(location = 106) uniform vec3 u_ball[16];
layout(location = 136) uniform float u_connect;  // core::SsaoPlan::connect (0: the plain pair rule)
layout(location = 138) uniform int u_stratum_pairs;  // core::SsaoPlan::stratum_pairs
layout(location = 140) uniform vec2 u_strata[64];    // core::SsaoPlan::strata

// r: AO; g, b: 1 here (the shadow mask and drop shadow passes write them); a: the linear view
// depth the bilateral filter tests (1e30: background).
layout(location = 0) out vec4 o_ao;

float linear_depth(float d) {
  if (d >= 1.0) return 1e30;  // background: infinitely far behind
  float ndc = 2.0 * d - 1.0;  // invert the GL perspective depth
  return u_projection[3][2] / (ndc + u_projection[2][2]);
}

float view_depth(ivec2 p) {
  p = clamp(p, ivec2(0), textureSize(u_depth, 0) - 1);
#if TL_BACK_FACES
  return texelFetch(u_layers, p, 0).r;
#else
  return linear_depth(texelFetch(u_depth, p, 0).r);
#endif
}

// The view-space point at window position `px` and view depth z (perspective, core's projection).
vec3 view_point(vec2 px, float z) {
  vec2 ndc = px / vec2(textureSize(u_depth, 0)) * 2.0 - 1.0;
  return vec3(z * (ndc.x + u_projection[2][0]) / u_projection[0][0],
              z * (ndc.y + u_projection[2][1]) / u_projection[1][1], -z);
}

// The share of [-h, h] inside [a0, a1] or [b0, infinity).
float union_share(float a0, float a1, float b0, float h) {
  float a = max(0.0, min(h, a1) - max(-h, a0));
  float b = max(0.0, h - max(-h, b0));
  float both = max(0.0, min(h, a1) - max(-h, max(a0, b0)));
  return clamp((a + b - both) / (2.0 * h), 0.0, 1.0);
}

// The occupied share of the line at unit-disk offset `p`; `valid` false when it lies in front
// (with TL_SECOND_FRONT, only when it lies off the screen).
// For a sample in front, `solid` is how surely it hides solid matter rather than empty space
// (core/ssao/ssao_plan.hpp, connect): 1 when the surface seen there lies within (connect - 1) R of
// the centre's point, 0 from connect R on.
float line_share(vec2 center_px, float z, float r_px, vec2 p, out bool valid, out float solid) {
  solid = 0.0;
  float h = u_radius * sqrt(max(0.0, 1.0 - dot(p, p)));  // the line's half-length in the sphere
  // The fetched point lies on the view ray through the sample's texel; the line is parallel to
  // the view axis. Where the surface, taken planar from the centre to that point, crosses the
  // line: d = z (1 - z / z_s), by similar triangles (core/ssao/ssao_plan.hpp). A sample off the
  // screen has no depth at all: it is invalid, and the pair rule fills it in.
  ivec2 texel = ivec2(floor(center_px + p * r_px));
  if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, textureSize(u_depth, 0)))) {
    valid = false;
    return 0.5;
  }
#if TL_BACK_FACES
  // The occupied interval is [d, d_back]; no back face behind the front one: open.
  vec4 layers = texelFetch(u_layers, texel, 0);
  float zs = layers.x, zb = layers.y;
  float d = z * (1.0 - z / zs);
  float db = zb < 1e29 ? z * (1.0 - z / zb) : 1e30;
#if TL_SECOND_FRONT
  // ... and from the second front layer on: the line is known up to its second back face, which
  // is taken to lie behind the sphere. An object wholly in front is no guess any more.
  float d2 = layers.z < 1e29 ? z * (1.0 - z / layers.z) : 1e30;
  valid = true;
  return union_share(d, db, d2, h);
#else
  valid = db >= -h;
  if (valid) return clamp((min(h, db) - max(-h, d)) / (2.0 * h), 0.0, 1.0);
#endif
#else
  float zs = view_depth(texel);
  float d = z * (1.0 - z / zs);
#endif
  valid = d >= -h;
#if TL_CONNECT
  if (!valid) {
    float dist = distance(view_point(vec2(texel) + 0.5, zs), view_point(center_px, z));
    solid = clamp(u_connect - dist / u_radius, 0.0, 1.0);
  }
#endif
  return clamp((h - d) / (2.0 * h), 0.0, 1.0);
}

// A mirrored pair of samples with weights w1, w2: the pair rule for invalid samples (1 minus the
// partner's share, 0.5 when both are invalid), moved toward fully occupied by `solid`.
float pair_value(vec2 c, float z, float r_px, vec2 p, float w1, float w2) {
  bool v1, v2;
  float g1, g2;
  float f1 = line_share(c, z, r_px, p, v1, g1);
  float f2 = line_share(c, z, r_px, -p, v2, g2);
  float a1 = v1 ? f1 : mix(v2 ? 1.0 - f2 : 0.5, 1.0, g1);
  float a2 = v2 ? f2 : mix(v1 ? 1.0 - f1 : 0.5, 1.0, g2);
  return w1 * a1 + w2 * a2;
}

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  float z = view_depth(pix);
  if (z > 1e29) {
    o_ao = vec4(0.5, 1.0, 1.0, 1e30);
    return;
  }
  float r_px = min(u_radius * u_pixels_per_unit / z, u_max_radius_px);
  vec2 c = vec2(pix) + 0.5;
  float ao = 0.0;
#if TL_REFERENCE
  float total = 0.0;
  for (int j = 0; j < u_grid; ++j) {
    for (int i = 0; i < u_grid; ++i) {
      vec2 p = (vec2(i, j) + 0.5) / float(u_grid) * 2.0 - 1.0;
      float r2 = dot(p, p);
      if (r2 >= 1.0) continue;
      float w = sqrt(1.0 - r2);  // chord length / 2: the line's share of the volume
      total += w;
      if (j * u_grid + i >= (u_grid * u_grid) / 2) continue;  // the mirror half adds itself below
      ao += pair_value(c, z, r_px, p, w, w);
    }
  }
  ao /= total;
#elif TL_POINTS
  int t = u_tile_size;
  float a = u_tile[(pix.y % t) * t + (pix.x % t)];
  mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
  int occluded = 0;
  for (int i = 0; i < 16; ++i) {
    vec3 s = u_ball[i];
    s.xy = rot * s.xy;
    // The point at view depth z + R s.z (behind is +), seen at screen offset R s.xy (at depth z).
    ivec2 texel = ivec2(floor(c + s.xy * r_px));
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, textureSize(u_depth, 0)))) {
      occluded += (s.z > 0.0) ? 1 : 0;  // off screen: assume the plane continues
      continue;
    }
    occluded += view_depth(texel) < z + u_radius * s.z ? 1 : 0;
  }
  ao = float(occluded) / 16.0;
#else
  int t = u_tile_size;
  int k = (pix.y % t) * t + (pix.x % t);
#if TL_STRATA
  // One pair a ring of equal volume, this pixel's own radii and angle; no centre sample.
  float w = 0.5 / float(u_stratum_pairs);
  for (int i = 0; i < u_stratum_pairs; ++i)
    ao += pair_value(c, z, r_px, u_strata[k * u_stratum_pairs + i], w, w);
#else
  float a = u_tile[k];
  mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
  ao = 0.5 * u_weights[0];
  for (int i = 0; i < u_pairs; ++i) {
    ao += pair_value(c, z, r_px, rot * u_points[1 + 2 * i], u_weights[1 + 2 * i], u_weights[2 + 2 * i]);
  }
#endif
#endif
  o_ao = vec4(ao, 1.0, 1.0, z);
}
