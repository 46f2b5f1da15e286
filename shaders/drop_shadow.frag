#version 450 core
// The drop shadow into the shared AO/shadow target's b channel (backend_modern/drop_shadow_pass.hpp;
// the box and its projection are core::DropShadowPlan's, core/shadows/drop_shadow.hpp). It runs on
// the box's own footprint (drop_shadow_box.vert rasterises the box) and elsewhere b keeps the
// SSAO pass's 1. Per pixel: the view position from the depth pre-pass, carried into the box's clip space (a straight-down ortho);
// outside the box's footprint or its thickness (the talk's thickness check: a pit below, a wall
// above) it is lit; inside, one compare against the caster's LOWEST surface under that texel (the
// map keeps the greatest depth, 0 where no caster is), so the character never shadows itself. No
// PCF: the talk found the cross-bilateral filter after it enough.
layout(binding = 0) uniform sampler2D u_depth;         // window depth of the pre-pass
layout(binding = 1) uniform sampler2D u_drop;  // the caster's lowest depth, straight down

layout(location = 0) uniform mat4 u_inverse_projection;
layout(location = 1) uniform mat4 u_view_to_box;
layout(location = 2) uniform float u_bias;  // the map's depth units

layout(location = 0) out vec4 o_mask;  // written to b alone (colour mask): 1 lit, 0 shadowed

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(u_depth, 0));
  float d = texelFetch(u_depth, pix, 0).r;
  float lit = 1.0;
  if (d < 1.0) {
    vec4 v = u_inverse_projection * vec4(gl_FragCoord.xy / size * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
    vec4 b = u_view_to_box * vec4(v.xyz / v.w, 1.0);
    vec3 c = b.xyz / b.w;
    if (all(lessThanEqual(abs(c), vec3(1.0)))) {
      vec3 s = c * 0.5 + 0.5;
      // The lowest of the 3x3 texels around: the caster's own walls, which stand on texel borders,
      // then see the surface under them rather than the one beside (no stripes on the character).
      ivec2 size_map = textureSize(u_drop, 0);
      ivec2 t = clamp(ivec2(s.xy * vec2(size_map)), ivec2(0), size_map - 1);
      float caster = 0.0;
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i)
          caster = max(caster, texelFetch(u_drop, clamp(t + ivec2(i, j), ivec2(0), size_map - 1), 0).r);
      }
      lit = (caster == 0.0 || s.z - u_bias <= caster) ? 1.0 : 0.0;
    }
  }
  o_mask = vec4(1.0, 1.0, lit, 1.0);
}
