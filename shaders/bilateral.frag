#version 450 core
// The 5x5 cross-bilateral filter, one separable direction per pass, on the three-channel target
// (AO; the world shadow and the drop shadow once the shadows issue fills them). Gaussian weights
// (sigma 1) from core::kBilateralWeights; a tap whose view depth differs from the centre's by more
// than u_threshold * z0 is rejected and the weights renormalised. As the talk describes, one pass
// reads 5 depths but only 3 colours: each side's two taps share one bilinear fetch placed at their
// weighted centre when both pass the depth test, or a point fetch of the one that passes.
layout(binding = 0) uniform sampler2D u_input;  // linear filtering on
layout(binding = 1) uniform sampler2D u_depth;

layout(location = 0) uniform mat4 u_projection;
layout(location = 1) uniform vec2 u_direction;  // (1, 0) or (0, 1)
layout(location = 2) uniform float u_threshold;
layout(location = 3) uniform float u_weights[5];

layout(location = 0) out vec4 o_filtered;

float view_depth(ivec2 p) {
  p = clamp(p, ivec2(0), textureSize(u_depth, 0) - 1);
  float d = texelFetch(u_depth, p, 0).r;
  if (d >= 1.0) return 1e30;
  return u_projection[3][2] / ((2.0 * d - 1.0) + u_projection[2][2]);
}

void main() {
  ivec2 pix = ivec2(gl_FragCoord.xy);
  vec2 size = vec2(textureSize(u_input, 0));
  float z0 = view_depth(pix);
  vec4 sum = texelFetch(u_input, pix, 0) * u_weights[2];
  float total = u_weights[2];
  for (int side = -1; side <= 1; side += 2) {
    ivec2 o1 = ivec2(u_direction) * side, o2 = 2 * o1;
    bool k1 = abs(view_depth(pix + o1) - z0) < u_threshold * z0;
    bool k2 = abs(view_depth(pix + o2) - z0) < u_threshold * z0;
    float w1 = u_weights[2 + side], w2 = u_weights[2 + 2 * side];
    if (k1 && k2) {  // one bilinear fetch between the two taps carries both weights
      vec2 at = vec2(pix) + 0.5 + u_direction * float(side) * (w1 + 2.0 * w2) / (w1 + w2);
      sum += texture(u_input, at / size) * (w1 + w2);
      total += w1 + w2;
    } else if (k1 || k2) {
      ivec2 at = k1 ? pix + o1 : pix + o2;
      sum += texelFetch(u_input, clamp(at, ivec2(0), ivec2(size) - 1), 0) * (k1 ? w1 : w2);
      total += k1 ? w1 : w2;
    }
  }
  o_filtered = sum / total;
}
