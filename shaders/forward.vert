#version 450 core
// The forward pass: positions and normals to view space. Every matrix comes from the FramePlan:
// as uniforms set per draw, or (TL_MULTI_DRAW) from the draw's slot of the per-draw buffer
// (backend_modern/draw_stream.hpp), with its albedo and texture flag handed on to forward.frag.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;  // TEXCOORD_0 (0 where the mesh has none)

layout(location = 1) uniform mat4 u_projection;

#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
struct DrawData {
  mat4 model;
  mat4 model_view;
  mat3 normal_view;
  vec3 albedo;
  int use_texture;
  int shadow_cookie;
};
layout(std430, binding = 0) readonly buffer Draws { DrawData draws[]; };
layout(location = 3) in uint a_draw;  // the command's baseInstance
flat out vec3 v_albedo;
flat out int v_use_texture;
#else
layout(location = 0) uniform mat4 u_model_view;
layout(location = 2) uniform mat3 u_normal_view;
#endif

out vec3 v_normal_view;
out vec3 v_position_view;
out vec2 v_uv;

void main() {
#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
  mat4 model_view = draws[a_draw].model_view;
  mat3 normal_view = draws[a_draw].normal_view;
  v_albedo = draws[a_draw].albedo;
  v_use_texture = draws[a_draw].use_texture;
#else
  mat4 model_view = u_model_view;
  mat3 normal_view = u_normal_view;
#endif
  vec4 p = model_view * vec4(a_position, 1.0);
  v_position_view = p.xyz;
  v_normal_view = normal_view * a_normal;
  v_uv = a_uv;
  gl_Position = u_projection * p;
}
