// builtin:town?blocks=N[&seed=S]: a procedural town for the culling and timing work, like the
// talk's town that players build up. Blocks sit on a square grid with streets between them; each
// holds a ground tile, 6 buildings (a body and a roof each), 8 props (lamp posts, trees, benches,
// crates) and 6 characters: at least 27 objects a block (a tree is two),
// so 4,000 blocks make over 108,000 objects. Every object
// is customised from a seeded random stream (sizes, colours from a palette, rotations, placement),
// and all of them share 8 small meshes placed by their world matrices, so 100k objects take ~15 MB.
// The random stream is splitmix64 with our own float mapping, so a seed gives the same town on
// every standard library.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {
namespace {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  float uniform(float lo, float hi) {  // [lo, hi), 24 bits
    return lo + (hi - lo) * static_cast<float>(next() >> 40) * (1.0f / 16777216.0f);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }

 private:
  uint64_t state_;
};

constexpr float kBlock = 30.0f;   // a block's side, metres
constexpr float kStreet = 10.0f;  // the street between blocks

enum MeshId {
  kUnitBox,
  kRoof,
  kLampPost,
  kTreeTrunk,
  kTreeCrown,
  kBench,
  kCrate,
  kFigure,
  kMeshes
};

Mesh figure_mesh() {
  // A 1.7 m townsperson, feet at y = 0: legs, torso, arms, head.
  Mesh m;
  auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
  for (float x : {-0.12f, 0.12f}) append_mesh(m, make_box({0.18f, 0.8f, 0.2f}), at({x, 0.4f, 0}));
  append_mesh(m, make_box({0.5f, 0.6f, 0.28f}), at({0, 1.1f, 0}));
  for (float x : {-0.33f, 0.33f}) append_mesh(m, make_box({0.13f, 0.55f, 0.15f}), at({x, 1.1f, 0}));
  append_mesh(m, make_uv_sphere(0.16f, 10, 6), at({0, 1.58f, 0}));
  return m;
}

Mesh bench_mesh() {
  Mesh m;
  auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
  append_mesh(m, make_box({1.6f, 0.08f, 0.45f}), at({0, 0.45f, 0}));
  append_mesh(m, make_box({1.6f, 0.4f, 0.06f}), at({0, 0.7f, -0.2f}));
  for (float x : {-0.7f, 0.7f}) append_mesh(m, make_box({0.08f, 0.45f, 0.4f}), at({x, 0.225f, 0}));
  return m;
}

// The shared meshes, each with its base at y = 0 (the unit box spans y 0..1).
void add_meshes(Scene& s) {
  s.meshes.resize(kMeshes);
  auto base_at_zero = [](Mesh m, float half_height) {
    Mesh out;
    append_mesh(out, m, glm::translate(glm::mat4(1.0f), {0, half_height, 0}));
    return out;
  };
  s.meshes[kUnitBox] = base_at_zero(make_box({1, 1, 1}), 0.5f);
  s.meshes[kRoof] = base_at_zero(make_box({1, 1, 1}), 0.5f);  // a slab, scaled thin and wider
  s.meshes[kLampPost] = make_cylinder(0.08f, 4.0f, 8);
  append_mesh(s.meshes[kLampPost], make_box({0.5f, 0.2f, 0.5f}),
              glm::translate(glm::mat4(1.0f), {0, 4.1f, 0}));
  s.meshes[kTreeTrunk] = make_cylinder(0.18f, 2.5f, 8);
  s.meshes[kTreeCrown] = make_uv_sphere(1.4f, 12, 8);
  s.meshes[kBench] = bench_mesh();
  s.meshes[kCrate] = base_at_zero(make_box({0.9f, 0.9f, 0.9f}), 0.45f);
  s.meshes[kFigure] = figure_mesh();
  const char* names[kMeshes] = {"box",        "roof",  "lamp_post", "tree_trunk",
                                "tree_crown", "bench", "crate",     "figure"};
  for (int i = 0; i < kMeshes; ++i) {
    s.meshes[i].name = names[i];
    compute_bounds(s.meshes[i]);
  }
}

// Palettes: walls, roofs, props, clothes; a colour is picked per object.
struct Palette {
  int first = 0;
  int count = 0;
  int pick(Random& r) const { return first + r.below(count); }
};

Palette add_palette(Scene& s, const std::string& name, glm::vec3 base, glm::vec3 spread, int n,
                    Random& r) {
  Palette p{static_cast<int>(s.materials.size()), n};
  for (int i = 0; i < n; ++i) {
    Material m;
    m.name = name + std::to_string(i);
    m.base_color =
        glm::clamp(base + spread * glm::vec3(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)),
                   glm::vec3(0.02f), glm::vec3(0.95f));
    s.materials.push_back(m);
  }
  return p;
}

glm::mat4 place(glm::vec3 at, float yaw_deg, glm::vec3 scale) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), at);
  m = glm::rotate(m, glm::radians(yaw_deg), glm::vec3(0, 1, 0));
  return glm::scale(m, scale);
}

class TownBuilder {
 public:
  TownBuilder(Scene& s, uint64_t seed) : s_(s), r_(seed) {
    ground_ = add_palette(s, "ground", {0.45f, 0.43f, 0.40f}, {0.05f, 0.05f, 0.05f}, 4, r_);
    walls_ = add_palette(s, "wall", {0.65f, 0.58f, 0.50f}, {0.25f, 0.25f, 0.25f}, 24, r_);
    roofs_ = add_palette(s, "roof", {0.45f, 0.22f, 0.18f}, {0.2f, 0.1f, 0.1f}, 12, r_);
    props_ = add_palette(s, "prop", {0.45f, 0.40f, 0.30f}, {0.25f, 0.2f, 0.2f}, 12, r_);
    leaves_ = add_palette(s, "leaves", {0.25f, 0.48f, 0.20f}, {0.1f, 0.15f, 0.08f}, 6, r_);
    clothes_ = add_palette(s, "clothes", {0.5f, 0.4f, 0.4f}, {0.45f, 0.4f, 0.45f}, 32, r_);
  }

  void block(int index, glm::vec2 origin) {
    const std::string b = "b" + std::to_string(index) + ".";
    add(b + "ground", kUnitBox, ground_.pick(r_),
        place({origin.x + kBlock / 2, -0.2f, origin.y + kBlock / 2}, 0, {kBlock, 0.2f, kBlock}));
    // Six buildings on a 3 x 2 grid of lots, each a body and a roof.
    for (int i = 0; i < 6; ++i) {
      const glm::vec2 lot = origin + glm::vec2(5.0f + 10.0f * (i % 3), 8.0f + 14.0f * (i / 3));
      const glm::vec3 size(r_.uniform(5, 8.5f), r_.uniform(3, 18), r_.uniform(5, 9));
      const float yaw = 90.0f * r_.below(4) + r_.uniform(-8, 8);
      const glm::vec3 at(lot.x, 0, lot.y);
      add(b + "house" + std::to_string(i), kUnitBox, walls_.pick(r_), place(at, yaw, size));
      add(b + "roof" + std::to_string(i), kRoof, roofs_.pick(r_),
          place(at + glm::vec3(0, size.y, 0), yaw,
                {size.x * 1.1f, r_.uniform(0.3f, 1.2f), size.z * 1.1f}));
    }
    // Eight props along the block's edge.
    for (int i = 0; i < 8; ++i) {
      const float t = r_.uniform(0, 4 * kBlock);
      const glm::vec2 p = origin + edge_point(t);
      const glm::vec3 at(p.x, 0, p.y);
      const float yaw = r_.uniform(0, 360);
      const std::string name = b + "prop" + std::to_string(i);
      switch (r_.below(4)) {
        case 0:
          add(name, kLampPost, props_.pick(r_), place(at, yaw, glm::vec3(r_.uniform(0.8f, 1.2f))));
          break;
        case 1: {
          const float k = r_.uniform(0.7f, 1.4f);
          add(name, kTreeTrunk, props_.pick(r_), place(at, yaw, glm::vec3(k)));
          add(name + "c", kTreeCrown, leaves_.pick(r_),
              place(at + glm::vec3(0, 2.5f * k + 0.8f * k, 0), yaw, glm::vec3(k)));
          break;
        }
        case 2:
          add(name, kBench, props_.pick(r_), place(at, yaw, glm::vec3(1)));
          break;
        default:
          add(name, kCrate, props_.pick(r_), place(at, yaw, glm::vec3(r_.uniform(0.6f, 1.5f))));
      }
    }
    // Six characters on the pavement, of varied height and build.
    for (int i = 0; i < 6; ++i) {
      const glm::vec2 p = origin + edge_point(r_.uniform(0, 4 * kBlock)) * 1.0f;
      const float h = r_.uniform(0.85f, 1.15f);
      add(b + "person" + std::to_string(i), kFigure, clothes_.pick(r_),
          place({p.x, 0, p.y}, r_.uniform(0, 360), {h * r_.uniform(0.85f, 1.2f), h, h}));
    }
  }

 private:
  // A point on the pavement 1.5 m inside the block's edge, `t` metres around it.
  static glm::vec2 edge_point(float t) {
    const float in = 1.5f, side = kBlock - 2 * in;
    const int edge = static_cast<int>(t / kBlock) % 4;
    const float u = in + std::fmod(t, kBlock) / kBlock * side;
    switch (edge) {
      case 0:
        return {u, in};
      case 1:
        return {kBlock - in, u};
      case 2:
        return {kBlock - u, kBlock - in};
      default:
        return {in, kBlock - u};
    }
  }

  void add(std::string name, int mesh, int material, const glm::mat4& world) {
    s_.objects.push_back({std::move(name), mesh, material, world});
  }

  Scene& s_;
  Random r_;
  Palette ground_, walls_, roofs_, props_, leaves_, clothes_;
};

}  // namespace

Result<Scene> make_town_scene(int blocks, uint64_t seed) {
  if (blocks < 1 || blocks > kMaxTownBlocks) {
    return bad_input("builtin:town: blocks must be in 1.." + std::to_string(kMaxTownBlocks) +
                     ", got " + std::to_string(blocks));
  }
  Scene s;
  s.source = "builtin:town?blocks=" + std::to_string(blocks) + "&seed=" + std::to_string(seed);
  add_meshes(s);
  s.objects.reserve(static_cast<size_t>(blocks) * 28);
  TownBuilder town(s, seed);
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(blocks))));
  for (int i = 0; i < blocks; ++i) {
    town.block(i, glm::vec2(i % columns, i / columns) * (kBlock + kStreet));
  }
  apply_default_lighting(s);
  // From above one corner, looking across the town's first blocks toward its centre.
  const float extent = columns * (kBlock + kStreet);
  const float view = std::min(extent, 400.0f);
  s.camera.position = {-0.15f * view, 0.35f * view + 12.0f, -0.15f * view};
  s.camera.target = {0.5f * view, 0.0f, 0.5f * view};
  s.camera.fov_y_deg = 60.0f;
  s.camera.near = 0.5f;
  s.camera.far = std::max(50.0f, 2.0f * std::sqrt(2.0f) * extent + 0.5f * view);
  // The camera looks over the whole town: the sun's cascades reach its far corner.
  s.settings.shadow_max_distance =
      glm::distance(s.camera.position, glm::vec3(extent, 0.0f, extent));
  return s;
}

}  // namespace twinlight::core
