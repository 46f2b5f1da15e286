#version 450 core
// The forward pass: positions and normals to view space. Every matrix comes from the FramePlan:
// as uniforms set per draw, or (TL_MULTI_DRAW) as per-instance attributes fetched from the
// per-draw buffer at the command's baseInstance (backend_modern/draw_stream.hpp), with the
// draw's albedo and texture flag handed on to forward.frag.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;  // TEXCOORD_0 (0 where the mesh has none)

layout(location = 1) uniform mat4 u_projection;

#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
layout(location = 3) in mat4 a_model_view;   // locations 3-6
layout(location = 11) in mat3 a_normal_view; // 11-13
layout(location = 14) in vec3 a_albedo;
layout(location = 15) in ivec2 a_flags;      // use_texture, shadow_cookie
flat out vec3 v_albedo;
flat out int v_use_texture;
#else
layout(location = 0) uniform mat4 u_model_view;
layout(location = 2) uniform mat3 u_normal_view;
#endif

out vec3 v_normal_view;
out vec3 v_position_view;
out vec2 v_uv;

// The main pass tests against the pre-pass's depth: both compute it the same way, bit for bit.
invariant gl_Position;

void main() {
#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
  mat4 model_view = a_model_view;
  mat3 normal_view = a_normal_view;
  v_albedo = a_albedo;
  v_use_texture = a_flags.x;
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
