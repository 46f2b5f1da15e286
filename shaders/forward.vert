#version 450 core
// The forward pass: positions and normals to view space. Every matrix comes from the FramePlan.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;  // TEXCOORD_0 (0 where the mesh has none)

layout(location = 0) uniform mat4 u_model_view;
layout(location = 1) uniform mat4 u_projection;
layout(location = 2) uniform mat3 u_normal_view;

out vec3 v_normal_view;
out vec3 v_position_view;
out vec2 v_uv;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_position_view = p.xyz;
  v_normal_view = u_normal_view * a_normal;
  v_uv = a_uv;
  gl_Position = u_projection * p;
}
