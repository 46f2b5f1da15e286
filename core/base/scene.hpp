// scene.hpp: the scene model every loader fills and plan_frame reads. Geometry is flattened to
// meshes placed by world matrices (glTF's node hierarchy is resolved at load time). Conventions
// are glTF's: right-handed, +Y up, metres, the camera looks down -Z.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/ssao_method.hpp"

namespace twinlight::core {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
};

// The axis-aligned box around `local` taken through the affine `m` (world bounds of a mesh).
// Arvo: the world box of a transformed box from the matrix's absolute values. Inline: it runs
// for every object every frame (core/base/culling.cpp object_bounds).
inline Bounds transform_bounds(const Bounds& local, const glm::mat4& m) {
  const glm::vec3 c = glm::vec3(m * glm::vec4(local.center(), 1.0f));
  const glm::vec3 e = 0.5f * (local.max - local.min);
  glm::vec3 w(0.0f);
  for (int i = 0; i < 3; ++i) w += glm::abs(glm::vec3(m[i])) * e[i];
  return {c - w, c + w};
}

struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit, one per position
  std::vector<uint32_t> indices;   // triangles
  Bounds bounds;                   // of positions, in the mesh's own space
  std::vector<glm::vec2> uvs;      // TEXCOORD_0, one per position, or empty when the mesh has none
};

struct Material {
  std::string name;
  glm::vec3 base_color{0.8f};   // linear RGB albedo
  int base_color_texture = -1;  // index into Scene::textures (multiplies base_color), or -1
};

// One placed mesh: what a draw call draws.
struct Object {
  std::string name;
  int mesh = 0;
  int material = 0;
  glm::mat4 world{1.0f};
  // The scene file's `shadow_cookie` lists it: its light-space depth is baked to each shadow
  // map's near plane (core/shadows/cascades.hpp, "Pancaking").
  bool shadow_cookie = false;
};

// Beyond this far / near ratio the float projection leaves depth no precision: measured on both
// backends, 1e7 renders and 1e8 draws nothing (near 1e-4 m, far 1e4 m).
inline constexpr double kMaxFarNearRatio = 1e7;

// No world-space coordinate may lie beyond +-1e9 (a mesh's vertices as placed, a camera, a
// translate): then a product of two stays far inside float range, and no NaN or Inf can reach an
// AOV through the lighting or shadow maths.
inline constexpr double kMaxCoordinate = 1e9;

struct Camera {
  glm::vec3 position{0.0f, 1.6f, 6.0f};
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 60.0f;
  float near = 0.1f;
  float far = 200.0f;
};

// One keyframe of the scene file's `camera_path`: where the camera is and looks at `time` seconds.
struct CameraKey {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f};
  float time = 0.0f;
};

// A flythrough (core/base/camera_path.hpp evaluates it). Keys are in time order, times strictly
// increasing and >= 0; none at all means the scene has no path. Only the pose is keyed: fov, near,
// far and up stay the scene camera's.
struct CameraPath {
  std::vector<CameraKey> keys;
  bool empty() const { return keys.empty(); }
};

// A directional light; `from` points toward the light (unit), colour is linear RGB.
struct DirectionalLight {
  glm::vec3 from{0.0f, 1.0f, 0.0f};
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
};

// An HDR lat-long environment map as part of a rig (scene file RIG.environment,
// core/sh/environment.hpp). The map is projected to radiance SH once, at load time.
struct EnvironmentDesc {
  std::string image;          // the file it was read from (resolved), for messages
  float intensity = 1.0f;     // multiplies the map's radiance, >= 0
  float rotation_deg = 0.0f;  // turns the map about +Y, counter-clockwise seen from above
  std::array<glm::vec3, 9> radiance_sh{};  // the map's own radiance SH9 (R&H order), unscaled, unturned
};

// A light rig as the artists wrote it: one directional light along each axis (colour times
// intensity, negative allowed), extra lights, precomputed radiance SH (sh9_radiance), or an
// HDR environment map; the parts add.
struct RigDesc {
  enum Axis { kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ };
  std::array<glm::vec3, 6> axes{};  // radiance-weighted colour of each axis light
  std::vector<DirectionalLight> lights;
  std::optional<std::array<glm::vec3, 9>> sh9_radiance;  // Ramamoorthi-Hanrahan order
  std::optional<EnvironmentDesc> environment;
};

// An ambient volume (the talk's artist-placed sphere or box): inside it the ambient blends from
// the light rig toward the dark rig. `size` is the full extent along the local axes (a sphere of
// size [4,4,4] has radius 2); `rotation_deg` = [x, y, z] degrees, applied about the world X axis,
// then Y, then Z (R = Rz * Ry * Rx); `scale_bias` only enlarges the proxy geometry drawn for it.
struct Volume {
  enum class Shape { kSphere, kBox };
  Shape shape = Shape::kSphere;
  glm::vec3 center{0.0f};
  glm::vec3 size{1.0f};
  glm::vec3 rotation_deg{0.0f};
  float falloff_start = 0.0f;  // in [0, 1): the blend is 1 out to this fraction of the radius
  float scale_bias = 1.05f;    // >= 1
};

// The main character's drop shadow (scene file `drop_shadow`, core/shadows/drop_shadow.hpp): a box
// `width` x `width` wide and `height` tall standing on the ground under object `node`.
struct DropShadowDesc {
  std::string node = "Hero";
  float width = 0.8f;
  float height = 2.0f;
};

// How casters between the sun and a cascade's pulled-in near plane are flattened onto it
// (core/shadows/cascades.hpp): per fragment by depth clamp, or per vertex in the vertex shader, the
// talk's console line, which bends a long triangle's depth and shows its sliver.
enum class Pancake { kUnset, kDepthClamp, kVertex };

struct RenderSettings {
  float exposure = 1.0f;  // linear multiplier before the tone map (core/sh/tone_map.hpp)
  // The modern path's obscurance (settings.ssao.method; the command line's --ssao overrides it).
  SsaoMethod ssao_method = SsaoMethod::kVolumetric;
  float ssao_radius = 0.5f;  // world radius of the obscurance sphere (settings.ssao.radius)
  // scene file settings.shadows: 0 = unset (core/shadows/cascades.hpp resolves 3 cascades of 512)
  int shadow_cascades = 0;
  int shadow_resolution = 0;
  Pancake shadow_pancake = Pancake::kUnset;  // settings.shadows.pancake
  float shadow_max_distance = 0.0f;          // settings.shadows.max_distance; 0 = unset (80 m)
  // True where the value was not set by the scene but follows its size (fit_settings_to_scene_size
  // in core/scene_io/scene_loader.hpp), so `info` can say where each came from.
  bool ssao_radius_from_size = false;
  bool shadow_max_distance_from_size = false;
};

// A decoded base-colour image: RGBA8, rows top first, sRGB-encoded bytes as the file stored them
// (alpha linear). The modern path samples them as sRGB; the legacy path takes them through
// core::legacy_texture (linear 8-bit, <= 1024 a side).
struct Texture {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
};

// A revision no Scene has had in this process: a counter in the upper 32 bits, so that bumping
// one scene's revision (++) cannot reach another's.
uint64_t next_geometry_revision();

struct Scene {
  std::string source;  // file path or builtin:NAME, for messages
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Object> objects;
  Camera camera;
  CameraPath camera_path;  // scene file `camera_path`; empty: none
  DirectionalLight sun{glm::normalize(glm::vec3(0.4f, 0.8f, 0.3f)), glm::vec3(1.0f), 2.0f};
  RigDesc light_rig;
  RigDesc dark_rig;
  std::vector<Volume> volumes;
  std::optional<DropShadowDesc> drop_shadow;  // none: no drop shadow
  RenderSettings settings;
  // Backends keep uploaded meshes and textures while this stays the same: bumped (++) when the
  // meshes change. Each Scene made starts at its own (next_geometry_revision), so one backend
  // given two scenes in turn never draws the first one's meshes for the second.
  uint64_t geometry_revision = next_geometry_revision();

  std::vector<Texture> textures;                        // Material::base_color_texture
  std::vector<std::pair<std::string, Camera>> cameras;  // a glTF's cameras by name, world placed
  std::vector<std::string>
      notes;                   // what the loader left out (skins, animations, ...), one line each
  bool sun_from_file = false;  // `sun` came from the file (a glTF directional light)

  int find_object(const std::string& name) const;
  size_t triangle_count() const;
};

}  // namespace twinlight::core
