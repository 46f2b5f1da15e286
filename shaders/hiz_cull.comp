#version 450 core
// Hi-Z occlusion culling of the main pass's indirect commands. For each command, its draw's box
// (the unit cube through DrawItem::query_box_view, padded in core) is projected; the pyramid
// level where the box's pixel rectangle spans at most 5x5 texels (TL_FINER) gives the farthest
// pre-pass depth over it; a box whose nearest depth lies behind that is hidden, and its command
// draws no instance. A box the near plane could cut (flag 0, or a corner before the near plane)
// is drawn untested. With u_layer_pad > 0 the same box, grown by that much in view space, culls a
// second list (vo's depth layers, SsaoPlan::back_faces): a draw wholly behind the first surface
// by more than the SSAO radius lies farther than R from every visible point, and no sample's
// chord reaches it. A third list, the depth pre-pass's draws that are not occluders
// (u_rest), is culled by the box as it is: the pyramid is then built from the occluders alone,
// and what lies behind them cannot change the pre-pass's depth.
layout(local_size_x = 64) in;
#ifndef TL_FINER
#define TL_FINER 2  // levels below the one where the box spans 2x2 texels: it spans 5x5 at most
#endif

struct Command {
  uint count, instance_count, first_index;
  int base_vertex;
  uint base_instance;
};
layout(std430, binding = 0) buffer Commands { Command commands[]; };
struct Box {
  mat4 box_view;
  uvec4 flags;  // x: tested
};
layout(std430, binding = 1) readonly buffer Boxes { Box boxes[]; };
layout(std430, binding = 2) buffer Counts { uint tested, occluded, layer_occluded; };
layout(std430, binding = 4) buffer LayerCommands { Command layer_commands[]; };
layout(std430, binding = 5) buffer RestCommands { Command rest_commands[]; };

// Level l: a texel per 2^(l+1) pixels a side, rows first, from hiz[u_level_offset[l]].
layout(std430, binding = 3) readonly buffer Pyramid { float hiz[]; };
layout(location = 0) uniform mat4 u_projection;
layout(location = 1) uniform uint u_count;
layout(location = 2) uniform ivec2 u_size;  // the pre-pass's pixels
layout(location = 3) uniform int u_levels;
layout(location = 4) uniform ivec2 u_level_size[16];
layout(location = 20) uniform uint u_level_offset[16];
layout(location = 36) uniform float u_layer_pad;  // view-space metres; 0: no layer list
layout(location = 37) uniform bool u_rest;        // whether the rest list is bound

// Corner c (bits: x, y, z) of the unit cube through `box` (to view space).
vec3 box_corner(const mat4 box, int c) {
  return (box * vec4((c & 1) != 0 ? 1.0 : -1.0, (c & 2) != 0 ? 1.0 : -1.0,
                     (c & 4) != 0 ? 1.0 : -1.0, 1.0)).xyz;
}

// The farthest first-surface depth over the pixels a box's corners (view space) cover, or -1
// where a corner lies before the near plane; `nearest` is the box's nearest window depth.
float farthest_behind(const vec3 corners[8], out float nearest) {
  vec3 lo = vec3(1e30), hi = vec3(-1e30);
  for (int c = 0; c < 8; ++c) {
    const vec4 clip = u_projection * vec4(corners[c], 1.0);
    if (clip.w <= 0.0 || clip.z < -clip.w) return -1.0;
    const vec3 ndc = clip.xyz / clip.w;
    lo = min(lo, ndc);
    hi = max(hi, ndc);
  }
  nearest = lo.z * 0.5 + 0.5;
  // Every pixel whose centre the box covers lies in [floor(lo), floor(hi)].
  const vec2 px_lo = (lo.xy * 0.5 + 0.5) * vec2(u_size), px_hi = (hi.xy * 0.5 + 0.5) * vec2(u_size);
  const ivec2 a = clamp(ivec2(floor(px_lo)), ivec2(0), u_size - 1);
  const ivec2 b = clamp(ivec2(floor(px_hi)), ivec2(0), u_size - 1);
  const int n = max(b.x - a.x, b.y - a.y) + 1;
  // 2^(level+1) >= n at TL_FINER 0; each level finer halves the texel and adds a texel or two.
  const int level = min(max(findMSB(n - 1) - TL_FINER, 0), u_levels - 1);
  const ivec2 size = u_level_size[level];
  const uint base = u_level_offset[level];
  const ivec2 ta = min(a >> (level + 1), size - 1), tb = min(b >> (level + 1), size - 1);
  float farthest = 0.0;
  for (int y = ta.y; y <= tb.y; ++y)
    for (int x = ta.x; x <= tb.x; ++x) farthest = max(farthest, hiz[base + uint(y * size.x + x)]);
  return farthest;
}

void main() {
  const uint j = gl_GlobalInvocationID.x;
  if (j >= u_count || boxes[j].flags.x == 0u) return;
  vec3 corners[8];
  for (int c = 0; c < 8; ++c) corners[c] = box_corner(boxes[j].box_view, c);
  atomicAdd(tested, 1u);
  // A corner before the near plane or behind the eye projects to nowhere useful: a large box
  // (a floor under the camera) is drawn without a test.
  float nearest;
  const float farthest = farthest_behind(corners, nearest);
  if (farthest < 0.0 || nearest <= farthest) return;
  commands[j].instance_count = 0u;
  atomicAdd(occluded, 1u);
  if (u_rest) rest_commands[j].instance_count = 0u;
  if (u_layer_pad <= 0.0) return;
  // The box grown by the pad along each of its axes. It is a world box turned into view space
  // (core's query box), so its axes stay at right angles, and the grown box holds every point
  // within the pad of it.
  mat4 grown = boxes[j].box_view;
  for (int k = 0; k < 3; ++k) {
    const float extent = length(grown[k].xyz);
    grown[k] *= (extent + u_layer_pad) / max(extent, 1e-6);
  }
  for (int c = 0; c < 8; ++c) corners[c] = box_corner(grown, c);
  const float farthest_grown = farthest_behind(corners, nearest);
  if (farthest_grown < 0.0 || nearest <= farthest_grown) return;
  layer_commands[j].instance_count = 0u;
  atomicAdd(layer_occluded, 1u);
}
