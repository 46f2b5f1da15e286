#version 450 core
// The horizon rival (--ssao horizon), in the style of GTAO (Jimenez et al. 2016): per pixel, a few
// slices through the view vector; along each, both sides, a few depth samples raise the horizon;
// the cosine-weighted visible arc between the two horizons is integrated in closed form. Every
// number (slice angles, step radii, radius, tile) comes from core::SsaoPlan (core/ssao/ssao_plan.hpp,
// which states the method and its output scale: ao = 1 - v / 2, a plane reads 0.5).
layout(binding = 0) uniform sampler2D u_depth;  // window depth of the pre-pass

layout(location = 0) uniform mat4 u_projection;
layout(location = 1) uniform float u_radius;
layout(location = 2) uniform float u_pixels_per_unit;
layout(location = 3) uniform float u_max_radius_px;
layout(location = 5) uniform int u_tile_size;
layout(location = 42) uniform float u_tile[64];
layout(location = 122) uniform float u_slice_angles[4];
layout(location = 126) uniform float u_step_radii[8];
layout(location = 134) uniform int u_slices;
layout(location = 135) uniform int u_steps;

// r: AO; g, b: 1 here (the shadow passes write them); a: linear view depth (ssao.frag).
layout(location = 0) out vec4 o_ao;

const float kPi = 3.14159265358979;

float view_depth(ivec2 p) {
  p = clamp(p, ivec2(0), textureSize(u_depth, 0) - 1);
  float d = texelFetch(u_depth, p, 0).r;
  if (d >= 1.0) return 1e30;  // background: infinitely far behind
  return u_projection[3][2] / ((2.0 * d - 1.0) + u_projection[2][2]);
}

// The view-space point of texel `p` (its centre), from the GL perspective projection.
vec3 view_position(ivec2 p) {
  float z = view_depth(p);
  vec2 ndc = (vec2(p) + 0.5) / vec2(textureSize(u_depth, 0)) * 2.0 - 1.0;
  return vec3(z * (ndc.x + u_projection[2][0]) / u_projection[0][0],
              z * (ndc.y + u_projection[2][1]) / u_projection[1][1], -z);
}

// The surface normal from the depth buffer: on each axis, the neighbour nearer in depth (so that
// an edge takes the side the pixel belongs to).
vec3 view_normal(ivec2 pix, vec3 p) {
  vec3 l = view_position(pix - ivec2(1, 0)), r = view_position(pix + ivec2(1, 0));
  vec3 d = view_position(pix - ivec2(0, 1)), u = view_position(pix + ivec2(0, 1));
  vec3 dx = abs(r.z - p.z) < abs(p.z - l.z) ? r - p : p - l;
  vec3 dy = abs(u.z - p.z) < abs(p.z - d.z) ? u - p : p - d;
  return normalize(cross(dx, dy));  // +x cross +y = +z: towards the camera
}

// The cosine-weighted visible arc from the view vector to horizon angle h, for the normal's angle
// n in the slice (the paper's equation 10, one side).
float arc(float h, float n) {
  return 0.25 * (-cos(2.0 * h - n) + cos(n) + 2.0 * h * sin(n));
}

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_depth, 0);
  float z = view_depth(pix);
  if (z > 1e29) {
    o_ao = vec4(0.5, 1.0, 1.0, 1e30);
    return;
  }
  vec3 p = view_position(pix);
  vec3 v = normalize(-p);
  vec3 normal = view_normal(pix, p);
  float r_px = min(u_radius * u_pixels_per_unit / z, u_max_radius_px);
  vec2 c = vec2(pix) + 0.5;
  int t = u_tile_size;
  float turn = u_tile[(pix.y % t) * t + (pix.x % t)] / float(u_slices);
  float visibility = 0.0, open = 0.0;
  for (int k = 0; k < u_slices; ++k) {
    float phi = u_slice_angles[k] + turn;
    vec3 dir = vec3(cos(phi), sin(phi), 0.0);  // view space; window y is up like view y
    vec3 ortho = dir - dot(dir, v) * v;
    vec3 axis = normalize(cross(ortho, v));
    vec3 proj_n = normal - axis * dot(normal, axis);
    float proj_len = length(proj_n);
    float cos_n = clamp(dot(proj_n, v) / max(proj_len, 1e-6), 0.0, 1.0);
    float n = sign(dot(ortho, proj_n)) * acos(cos_n);
    // Side 0 looks along +dir (positive angles), side 1 along -dir; each starts at its tangent.
    float horizon0 = cos(n + 0.5 * kPi), horizon1 = cos(n - 0.5 * kPi);
    for (int j = 0; j < u_steps; ++j) {
      vec2 offset = dir.xy * max(u_step_radii[j] * r_px, 1.0);
      for (int side = 0; side < 2; ++side) {
        ivec2 texel = ivec2(floor(c + (side == 0 ? offset : -offset)));
        if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) continue;
        vec3 delta = view_position(texel) - p;
        float dist = length(delta);
        if (dist >= u_radius || dist < 1e-5) continue;  // only what lies within the sphere
        float h = dot(delta / dist, v);
        if (side == 0)
          horizon0 = max(horizon0, h);
        else
          horizon1 = max(horizon1, h);
      }
    }
    float h0 = -acos(clamp(horizon1, -1.0, 1.0)), h1 = acos(clamp(horizon0, -1.0, 1.0));
    h0 = n + clamp(h0 - n, -0.5 * kPi, 0.5 * kPi);
    h1 = n + clamp(h1 - n, -0.5 * kPi, 0.5 * kPi);
    visibility += proj_len * (arc(h0, n) + arc(h1, n));
    open += proj_len * (cos(n) + n * sin(n));  // the same slice with nothing above its tangents
  }
  // The slices' visible arcs over their open-hemisphere values (core/ssao/ssao_plan.hpp): a ratio
  // estimator, 1 on any plane with any 2 slices, where the plain mean reads a 60-degree plane
  // 0.95..1.04 by slice angle.
  visibility = clamp(visibility / max(open, 1e-6), 0.0, 1.0);
  o_ao = vec4(1.0 - 0.5 * visibility, 1.0, 1.0, z);
}
