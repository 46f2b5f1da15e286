#version 450 core
// The forward pass: per-pixel SH ambient (the light rig lerped toward the dark rig by the volume
// buffer), per-pixel sun Lambert, albedo, linear HDR, the tone map.
// The SH arrives as the polynomial of core::sh_polynomial, already in view space, so this shader
// holds no lighting constant of its own. The colour equation mirrors core::shade_color exactly.
in vec3 v_normal_view;
in vec3 v_position_view;
in vec2 v_uv;

#if defined(TL_MULTI_DRAW) && TL_MULTI_DRAW
flat in vec3 v_albedo;  // the draw's, from the per-draw buffer (forward.vert)
flat in int v_use_texture;
#define ALBEDO v_albedo
#define USE_TEXTURE v_use_texture
#else
layout(location = 3) uniform vec3 u_albedo;
layout(location = 22) uniform int u_use_texture;
#define ALBEDO u_albedo
#define USE_TEXTURE u_use_texture
#endif
layout(location = 4) uniform vec3 u_sun_dir_view;
layout(location = 5) uniform vec3 u_sun_radiance;
layout(location = 6) uniform float u_exposure;
layout(location = 7) uniform int u_use_volumes;
layout(location = 8) uniform vec3 u_sh[9];
layout(location = 17) uniform vec3 u_dark[4];  // the dark rig: its first 4 coefficients only
layout(binding = 1) uniform sampler2D u_volume_keep;  // product of (1 - blend) over the volumes
layout(location = 21) uniform int u_use_ao;
layout(binding = 2) uniform sampler2D u_ao;  // filtered obscurance; 0.5 = nothing in the way
layout(binding = 3) uniform sampler2D u_base_color;  // GL_SRGB8_ALPHA8: sampled as linear
layout(location = 23) uniform int u_use_shadow;
layout(location = 24) uniform float u_drop_strength;  // core::DropShadowPlan::strength (0: none)
layout(binding = 4) uniform sampler2D u_shadow;  // the filtered AO/shadow target: g = sun shadow

layout(location = 0) out vec4 o_color;
#if TL_AOVS
layout(location = 1) out vec4 o_ambient;
layout(location = 2) out vec4 o_direct;
layout(location = 3) out vec4 o_normal;
layout(location = 4) out float o_depth;
layout(location = 5) out float o_volume;
#endif

vec3 sh_ambient(vec3 n) {
  return u_sh[0] + u_sh[1] * n.y + u_sh[2] * n.z + u_sh[3] * n.x + u_sh[4] * (n.x * n.y) +
         u_sh[5] * (n.y * n.z) + u_sh[6] * (3.0 * n.z * n.z - 1.0) + u_sh[7] * (n.x * n.z) +
         u_sh[8] * (n.x * n.x - n.y * n.y);
}

vec3 srgb_oetf(vec3 x) {
  x = clamp(x, 0.0, 1.0);
  return mix(12.92 * x, 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), x));
}

vec3 dark_ambient(vec3 n) { return u_dark[0] + u_dark[1] * n.y + u_dark[2] * n.z + u_dark[3] * n.x; }

void main() {
  vec3 n = normalize(v_normal_view);
  float volume = 0.0;
  if (u_use_volumes != 0) volume = 1.0 - texelFetch(u_volume_keep, ivec2(gl_FragCoord.xy), 0).r;
  vec3 ambient = mix(sh_ambient(n), dark_ambient(n), volume);
  vec3 direct = u_sun_radiance * max(0.0, dot(n, u_sun_dir_view));
  // core::shade_color: the ambient term within [0, 2] and the sun term within [0, 1] after
  // exposure, as the fixed-function combiners of the legacy path hold them; then clip and sRGB.
  // core/ssao/ssao_plan.hpp: visibility = clamp(2 (1 - ao), 0, 1) scales the ambient in the colour only.
  float visibility = 1.0;
  if (u_use_ao != 0) visibility = clamp(2.0 * (1.0 - texelFetch(u_ao, ivec2(gl_FragCoord.xy), 0).r), 0.0, 1.0);
  // The sun's shadow (1 lit, 0 shadowed; docs/aovs.md: it multiplies `direct`), after the filter.
  float shadow = 1.0;
  // The drop shadow (b) darkens the whole light by its strength, so it shows inside world shadow.
  float drop = 1.0;
  if (u_use_shadow != 0) {
    vec4 mask = texelFetch(u_shadow, ivec2(gl_FragCoord.xy), 0);
    shadow = mask.g;
    drop = 1.0 - u_drop_strength * (1.0 - mask.b);
  }
  // The base-colour texel multiplies the clipped sum, as the legacy path's last combiner unit does.
  vec3 texel = USE_TEXTURE != 0 ? texture(u_base_color, v_uv).rgb : vec3(1.0);
  vec3 lit = ALBEDO * clamp(ambient * visibility * u_exposure, 0.0, 2.0) +
             min(ALBEDO * direct * shadow * u_exposure, vec3(1.0));
  lit = texel * clamp(lit, 0.0, 1.0) * drop;
  o_color = vec4(srgb_oetf(lit), 1.0);
#if TL_AOVS
  o_ambient = vec4(ambient, 1.0);
  o_direct = vec4(direct, 1.0);
  o_normal = vec4(n, 1.0);
  o_depth = -v_position_view.z;
  o_volume = volume;
#endif
}
