#version 450 core
// The drop-shadow box as geometry, the talk's way: the unit cube [-1, 1]^3 from gl_VertexID
// alone (36 vertices, 12 triangles, counter-clockwise seen from outside), placed by
// core::DropShadowPlan::box_model_view. The pass draws its back faces only, with depth clamp, so
// every pixel whose visible surface lies inside the box is covered once, whether the camera is
// outside the box, inside it, or the box crosses the near or far plane; drop_shadow.frag then
// runs on the box's footprint instead of the whole screen.
layout(location = 8) uniform mat4 u_box_model_view;
layout(location = 9) uniform mat4 u_projection;

// Per face: the axis, the side and the two tangent axes in counter-clockwise order outside.
const ivec4 kFaces[6] = ivec4[6](ivec4(0, 1, 1, 2), ivec4(0, -1, 2, 1), ivec4(1, 1, 2, 0),
                                 ivec4(1, -1, 0, 2), ivec4(2, 1, 0, 1), ivec4(2, -1, 1, 0));
const vec2 kCorners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1),
                                 vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  ivec4 f = kFaces[gl_VertexID / 6];
  vec2 c = kCorners[gl_VertexID % 6];
  vec3 p;
  p[f.x] = float(f.y);
  p[f.z] = c.x;
  p[f.w] = c.y;
  gl_Position = u_projection * (u_box_model_view * vec4(p, 1.0));
}
