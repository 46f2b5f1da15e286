#version 450 core
// Depth-only pre-pass: a position-only stream, the same transform as forward.vert.
layout(location = 0) in vec3 a_position;

layout(location = 0) uniform mat4 u_model_view;
layout(location = 1) uniform mat4 u_projection;

void main() { gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0)); }
