#version 450 core
// Ambient-volume proxy (unit ball or cube, scale_bias applied by the plan's proxy_model_view).
layout(location = 0) in vec3 a_position;

layout(location = 0) uniform mat4 u_proxy_model_view;
layout(location = 1) uniform mat4 u_projection;

void main() { gl_Position = u_projection * (u_proxy_model_view * vec4(a_position, 1.0)); }
