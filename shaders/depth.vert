#version 450 core
// Depth-only draws (the pre-pass and the shadow cascades): a position-only stream, the same
// transform as forward.vert. In a cascade, u_depth_mode flattens casters onto the pulled-in near
// plane (core/shadows/cascades.hpp, "Pancaking"): 1 clamps each vertex (the talk's console line; the
// pass then leaves depth clamp off), 2 is the shadow cookie: every vertex on the near plane.
layout(location = 0) in vec3 a_position;

layout(location = 0) uniform mat4 u_model_view;
layout(location = 1) uniform mat4 u_projection;
layout(location = 2) uniform int u_depth_mode = 0;

void main() {
  gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0));
  if (u_depth_mode == 1) gl_Position.z = max(gl_Position.z, -gl_Position.w);
  if (u_depth_mode == 2) gl_Position.z = -gl_Position.w;
}
