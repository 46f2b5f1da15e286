#version 450 core
// Depth-only draws (the pre-pass and the shadow cascades): a position-only stream, the same
// transform as forward.vert. In a cascade, u_depth_mode flattens casters onto the pulled-in near
// plane (core/shadows/cascades.hpp, "Pancaking"): 1 clamps each vertex (the talk's console line; the
// pass then leaves depth clamp off), 2 is the shadow cookie: every vertex on the near plane.
// TL_MULTI_DRAW: the transform and the cookie are the draw's per-instance attributes, fetched
// from the per-draw buffer at the command's baseInstance (backend_modern/draw_stream.hpp).
// TL_WORLD 1 (the cascades) reads the model matrix (u_projection is then the light's
// view-projection) and the cookie flag; 0 (the pre-pass layers) the model-view alone, with no
// pancaking, so that gl_Position comes from the same expression over the same attribute as in
// forward.vert, which the main pass's depth test relies on.
layout(location = 0) in vec3 a_position;

layout(location = 1) uniform mat4 u_projection;
layout(location = 2) uniform int u_depth_mode = 0;
#ifndef TL_WORLD
#define TL_WORLD 0
#endif
#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
#define TL_PANCAKE TL_WORLD
#if TL_WORLD
layout(location = 7) in mat4 a_model;    // locations 7-10
layout(location = 15) in ivec2 a_flags;  // use_texture, shadow_cookie
#else
layout(location = 3) in mat4 a_model_view;  // locations 3-6
#endif
#else
#define TL_PANCAKE 1
layout(location = 0) uniform mat4 u_model_view;
#endif

// The main pass tests against the pre-pass's depth: both compute it the same way, bit for bit.
invariant gl_Position;

void main() {
#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW && TL_WORLD
  mat4 model_view = a_model;
  int mode = a_flags.y != 0 ? 2 : u_depth_mode;
#elif defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
  mat4 model_view = a_model_view;
#else
  mat4 model_view = u_model_view;
  int mode = u_depth_mode;
#endif
  gl_Position = u_projection * (model_view * vec4(a_position, 1.0));
#if TL_PANCAKE
  if (mode == 1) gl_Position.z = max(gl_Position.z, -gl_Position.w);
  if (mode == 2) gl_Position.z = -gl_Position.w;
#endif
}
