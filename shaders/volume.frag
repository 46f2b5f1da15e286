#version 450 core
// Ambient-volume pass: the surface point under this pixel, rebuilt from the pre-pass depth, taken
// into the volume's unit space; its blend b is core::volume_blend's closed form (core/sh/volume.hpp):
// sphere x = |u|; box x = |cube_to_ball(u)| inside the unit cube; b = clamp((1-x)/(1-f), 0, 1).
// The output is 1 - b, multiplied into the buffer (blend ZERO, SRC_COLOR), so overlapping
// volumes give 1 - (1 - a)(1 - b); the main pass reads 1 - buffer.
layout(binding = 0) uniform sampler2D u_depth;

layout(location = 2) uniform mat4 u_inverse_projection;
layout(location = 3) uniform mat4 u_view_to_volume;
layout(location = 4) uniform int u_shape;  // 0 sphere, 1 box
layout(location = 5) uniform float u_falloff_start;
layout(location = 6) uniform vec2 u_viewport;

layout(location = 0) out vec4 o_keep;

vec3 cube_to_ball(vec3 c) {
  vec3 s = c * c;
  return c * sqrt(max(vec3(0.0), vec3(1.0 - s.y / 2.0 - s.z / 2.0 + s.y * s.z / 3.0,
                                      1.0 - s.z / 2.0 - s.x / 2.0 + s.z * s.x / 3.0,
                                      1.0 - s.x / 2.0 - s.y / 2.0 + s.x * s.y / 3.0)));
}

void main() {
  float d = texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r;
  if (d >= 1.0) {  // no surface under this pixel
    o_keep = vec4(1.0);
    return;
  }
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec4 v = u_inverse_projection * vec4(ndc, 2.0 * d - 1.0, 1.0);
  vec3 u = (u_view_to_volume * vec4(v.xyz / v.w, 1.0)).xyz;
  float x;
  if (u_shape == 0) {
    x = length(u);
  } else {
    x = max(abs(u.x), max(abs(u.y), abs(u.z))) > 1.0 ? 2.0 : length(cube_to_ball(u));
  }
  float b = clamp((1.0 - x) / (1.0 - u_falloff_start), 0.0, 1.0);
  o_keep = vec4(1.0 - b);
}
