// builtin:default, made in code: a corner of floor and two walls, stairs on columns, a crate, a
// ball, the figure `Hero`, and a box room open toward the camera (the indoor area that the
// ambient volume darkens). Every part is a closed mesh, so the references can ray-cast it.
// About 3k triangles: lean like a Wii level (the legacy path sets up ~1M triangles/s here).
#include "core/scene_io/builtin_scene.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "core/sh/rig_presets.hpp"

namespace twinlight::core {
namespace {

glm::mat4 at(glm::vec3 p) {
  return glm::translate(glm::mat4(1.0f), p);
}

class Builder {
 public:
  explicit Builder(Scene& s) : s_(s) {}
  int material(const std::string& name, glm::vec3 albedo) {
    s_.materials.push_back({name, albedo});
    return static_cast<int>(s_.materials.size() - 1);
  }
  void object(const std::string& name, Mesh mesh, int material, const glm::mat4& world) {
    mesh.name = name;
    s_.meshes.push_back(std::move(mesh));
    s_.objects.push_back({name, static_cast<int>(s_.meshes.size() - 1), material, world});
  }

 private:
  Scene& s_;
};

Mesh stairs_mesh(int steps) {
  // Floating slabs rising along +X, each held up by two columns: shadows fall between them.
  Mesh m;
  for (int i = 0; i < steps; ++i) {
    const float top = 0.35f * (i + 1);
    append_mesh(m, make_box({0.6f, 0.12f, 1.6f}), at({0.6f * i, top - 0.06f, 0.0f}));
  }
  return m;
}

Mesh columns_mesh(int steps) {
  Mesh m;
  for (int i = 0; i < steps; ++i) {
    const float h = 0.35f * (i + 1) - 0.12f;
    for (float z : {-0.6f, 0.6f}) append_mesh(m, make_cylinder(0.07f, h, 10), at({0.6f * i, 0, z}));
  }
  return m;
}

Mesh hero_mesh() {
  // A toy-sized figure, 1.3 m tall: legs, torso, arms, head. Feet at y = 0.
  Mesh m;
  for (float x : {-0.11f, 0.11f})
    append_mesh(m, make_box({0.16f, 0.55f, 0.18f}), at({x, 0.275f, 0}));
  append_mesh(m, make_box({0.44f, 0.5f, 0.26f}), at({0, 0.8f, 0}));
  for (float x : {-0.3f, 0.3f}) append_mesh(m, make_box({0.12f, 0.46f, 0.14f}), at({x, 0.8f, 0}));
  append_mesh(m, make_uv_sphere(0.17f, 16, 10), at({0, 1.2f, 0}));
  return m;
}

// Surfaces inside the indoor volume are split into cells of at most this size: the legacy path
// blends the rigs per vertex, and docs/ambient-volumes.md states its accuracy at this tessellation.
constexpr float kIndoorCell = 0.2f;

Mesh room_mesh() {
  // A 4 x 2.6 x 4 m room with walls 0.15 m thick and a roof; its +Z side is open.
  Mesh m;
  const float w = 4.0f, h = 2.6f, d = 4.0f, t = 0.15f, c = kIndoorCell;
  append_mesh(m, make_box_tessellated({w, h, t}, c), at({0, h / 2, -d / 2 + t / 2}));  // back
  append_mesh(m, make_box_tessellated({t, h, d}, c), at({-w / 2 + t / 2, h / 2, 0}));  // left
  append_mesh(m, make_box_tessellated({t, h, d}, c), at({w / 2 - t / 2, h / 2, 0}));   // right
  append_mesh(m, make_box_tessellated({w, t, d}, c), at({0, h + t / 2, 0}));           // roof
  return m;
}

// Grid lines every 2 m, and every kIndoorCell over [lo, hi] (the indoor volume's footprint).
std::vector<float> floor_lines(float lo, float hi) {
  std::vector<float> v;
  for (float x = -10.0f; x < lo - 0.5f; x += 2.0f) v.push_back(x);
  for (int k = 0; lo + k * kIndoorCell <= hi + 1e-4f; ++k) v.push_back(lo + k * kIndoorCell);
  for (float x = 10.0f - 2.0f * std::floor((10.0f - hi - 0.5f) / 2.0f); x <= 10.0f + 1e-4f;
       x += 2.0f) {
    if (x > hi + 0.5f) v.push_back(x);
  }
  if (v.back() < 10.0f - 1e-4f) v.push_back(10.0f);
  return v;
}

Mesh floor_mesh() {
  // A 20 x 20 m slab 1 m thick (solid ground for the ray-cast ao_truth), top at y = 0, on one grid:
  // coarse, but 0.2 m cells under the indoor volume (x 0.1..6.9, z -5.9..0.9), with no T-junction
  // between the two.
  return make_grid_slab(floor_lines(0.1f, 6.9f), floor_lines(-5.9f, 0.9f), -1.0f, 0.0f);
}

Scene default_scene() {
  Scene s;
  s.source = "builtin:default";
  Builder b(s);
  const int floor = b.material("floor", {0.55f, 0.47f, 0.38f});
  const int wall = b.material("wall", {0.75f, 0.72f, 0.66f});
  const int wood = b.material("stairs", {0.62f, 0.36f, 0.24f});
  const int stone = b.material("columns", {0.70f, 0.70f, 0.72f});
  const int crate = b.material("crate", {0.80f, 0.56f, 0.22f});
  const int ball = b.material("ball", {0.80f, 0.14f, 0.10f});
  const int hero = b.material("hero", {0.22f, 0.36f, 0.78f});
  const int room = b.material("room", {0.60f, 0.66f, 0.56f});

  b.object("Floor", floor_mesh(), floor, glm::mat4(1.0f));
  b.object("Wall_North", make_box({18.0f, 4.0f, 1.0f}), wall, at({1.0f, 2.0f, -6.5f}));
  b.object("Wall_West", make_box({1.0f, 4.0f, 14.0f}), wall, at({-8.5f, 2.0f, 0.7f}));
  b.object("Stairs", stairs_mesh(6), wood, at({-6.5f, 0, -4.6f}));
  b.object("Columns", columns_mesh(6), stone, at({-6.5f, 0, -4.6f}));
  b.object("Crate", make_box({1.0f, 1.0f, 1.0f}), crate,
           glm::rotate(at({-3.0f, 0.5f, 0.8f}), glm::radians(25.0f), glm::vec3(0, 1, 0)));
  b.object("Ball", make_uv_sphere(0.6f, 32, 20), ball, at({-0.2f, 0.6f, 1.8f}));
  b.object("Hero", hero_mesh(), hero,
           glm::rotate(at({-1.6f, 0, 2.6f}), glm::radians(20.0f), glm::vec3(0, 1, 0)));
  b.object("Room", room_mesh(), room, at({3.5f, 0, -2.5f}));

  // The indoor area's volume: a box larger than the room, with the talk's delayed falloff, so
  // that even the room's inner corners (radius 0.87 after the cube-to-ball map) are mostly dark
  // and the blend fades out over the floor past the open side. It stops short of Wall_North.
  Volume indoor;
  indoor.shape = Volume::Shape::kBox;
  indoor.center = {3.5f, 1.3f, -2.5f};
  indoor.size = {6.6f, 4.4f, 6.6f};
  indoor.falloff_start = 0.85f;
  s.volumes.push_back(indoor);

  s.camera.position = {3.4f, 3.4f, 8.4f};
  s.camera.target = {0.2f, 0.9f, -2.4f};
  s.camera.fov_y_deg = 60.0f;
  s.camera.near = 0.1f;
  s.camera.far = 100.0f;

  s.sun = {glm::normalize(glm::vec3(0.45f, 0.8f, 0.35f)), {1.0f, 0.94f, 0.84f}, 1.2f};
  s.settings.exposure = 0.7f;
  s.drop_shadow = DropShadowDesc{"Hero", 0.8f, 2.0f};  // the talk's platforming cue

  s.light_rig = day_rig();  // core/sh/rig_presets
  // The dark rig (indoors): dim, evaluated from its first 4 coefficients only.
  RigDesc& d = s.dark_rig;
  d.axes[RigDesc::kPosY] = {0.05f, 0.05f, 0.08f};
  d.axes[RigDesc::kPosX] = {0.03f, 0.03f, 0.03f};
  d.axes[RigDesc::kNegX] = {0.03f, 0.03f, 0.03f};
  d.axes[RigDesc::kPosZ] = {0.03f, 0.03f, 0.03f};
  d.axes[RigDesc::kNegZ] = {0.03f, 0.03f, 0.03f};
  return s;
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  return {"default", "town"};
}

// "town", "town?blocks=N", "town?blocks=N&seed=S" (either order): N in 1..kMaxTownBlocks.
static Result<Scene> town_from_query(const std::string& name) {
  int blocks = kDefaultTownBlocks;
  uint64_t seed = 1;
  const size_t q = name.find('?');
  std::string query = q == std::string::npos ? "" : name.substr(q + 1);
  const std::string usage = "builtin:" + name +
                            ": expected builtin:town?blocks=N&seed=S with N in 1.." +
                            std::to_string(kMaxTownBlocks);
  while (q != std::string::npos) {
    const size_t amp = query.find('&');
    const std::string item = query.substr(0, amp);
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq),
                      value = eq == std::string::npos ? "" : item.substr(eq + 1);
    bool digits = !value.empty() && value.size() <= 20 &&
                  value.find_first_not_of("0123456789") == std::string::npos;
    if (!digits) return bad_input(usage);
    const unsigned long long v = std::stoull(value);  // throws out_of_range past 2^64 - 1
    if (key == "blocks") {
      if (v < 1 || v > static_cast<unsigned long long>(kMaxTownBlocks)) return bad_input(usage);
      blocks = static_cast<int>(v);
    } else if (key == "seed") {
      seed = v;
    } else {
      return bad_input(usage);
    }
    if (amp == std::string::npos) break;
    query = query.substr(amp + 1);
  }
  return make_town_scene(blocks, seed);
}

Result<Scene> make_builtin_scene(const std::string& name) {
  if (name == "default") return default_scene();
  if (name == "town" || name.rfind("town?", 0) == 0) {
    try {
      return town_from_query(name);
    } catch (const std::exception&) {  // std::stoull out of range
      return bad_input("builtin:" + name + ": a number is out of range");
    }
  }
  std::string known;
  for (const std::string& n : builtin_scene_names()) known += (known.empty() ? "" : ", ") + n;
  return bad_input("builtin:" + name + ": no such builtin scene (known: " + known + ")");
}

}  // namespace twinlight::core
