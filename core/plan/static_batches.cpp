#include "core/plan/static_batches.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/plan/batch_eligibility.hpp"

namespace twinlight::core {
namespace {

// By measurement on the 400-block town (llvmpipe, 640x480): 8 cells a side (3,080 batches) drew
// the frame ~10 % slower than 4 (1,416) and 2 (360) about as fast; the view sees nearly all of it,
// so culling gains little from small cells and the draw count is what matters.
constexpr float kAutoCellsPerSide = 4.0f;
constexpr float kMinAutoCell = 32.0f;  // metres: below this a cell holds too little to merge
// Depth batches: members are classed by radius in octaves, and each class is grouped in cells
// kCellsPerRadius times its largest radius a side, within [cell_size / 8, cell_size]. The
// contribution rule's reach grows with the radius, so a class's cells stay a small part of it.
constexpr float kCellsPerRadius = 16.0f;
constexpr float kFinestCell = 1.0f / 8.0f;  // of cell_size

Bounds unite(const Bounds& a, const Bounds& b) {
  return {glm::min(a.min, b.min), glm::max(a.max, b.max)};
}

// The member's positions and triangles through its world matrix, appended to `out`: one
// expression for the material batches and the depth batches, so both hold the same depths.
void append_placed_positions(Mesh& out, const Mesh& m, const glm::mat4& world) {
  const uint32_t base = uint32_t(out.positions.size());
  for (const glm::vec3& p : m.positions) out.positions.push_back(glm::vec3(world * glm::vec4(p, 1.0f)));
  for (uint32_t i : m.indices) out.indices.push_back(base + i);
}

// The same with normals by the inverse transpose (GL_NORMALIZE renormalises them after the view,
// as it does for a list drawn alone) and the uvs where asked.
void append_placed(Mesh& out, const Mesh& m, const glm::mat4& world, bool uvs) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
  append_placed_positions(out, m, world);
  for (const glm::vec3& n : m.normals) out.normals.push_back(normal_matrix * n);
  if (uvs) out.uvs.insert(out.uvs.end(), m.uvs.begin(), m.uvs.end());
}

// The groups of at least `min_members`, in the order of their first members.
template <class Key>
std::vector<std::pair<const Key*, const std::vector<int>*>> by_first_member(
    const std::map<Key, std::vector<int>>& groups, size_t min_members) {
  std::vector<std::pair<const Key*, const std::vector<int>*>> kept;
  for (const auto& [key, members] : groups)
    if (members.size() >= min_members) kept.emplace_back(&key, &members);
  std::sort(kept.begin(), kept.end(),
            [](const auto& a, const auto& b) { return a.second->front() < b.second->front(); });
  return kept;
}

float radius_of(const Bounds& b) { return 0.5f * glm::length(b.max - b.min); }

// out.depth_batches from the batched objects (out.batch_of_object), in the order of their first
// members.
void build_depth_batches(const Scene& scene, const std::vector<Bounds>& world, glm::vec3 origin,
                         StaticBatches& out) {
  using Key = std::tuple<int, int, int>;  // radius octave, cell x, cell z
  std::map<Key, std::vector<int>> groups;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (out.batch_of_object[i] < 0) continue;
    const float r = std::max(radius_of(world[i]), 1e-6f);
    const int octave = int(std::floor(std::log2(r)));
    const float side = std::clamp(kCellsPerRadius * std::exp2(float(octave + 1)),
                                  kFinestCell * out.cell_size, out.cell_size);
    const glm::vec3 c = world[i].center();
    groups[{octave, int(std::floor((c.x - origin.x) / side)), int(std::floor((c.z - origin.z) / side))}]
        .push_back(int(i));
  }
  for (const auto& [key, group] : by_first_member(groups, 1)) {
    DepthBatch& d = out.depth_batches.emplace_back();
    d.octave = std::get<0>(*key);
    d.cell = {std::get<1>(*key), std::get<2>(*key)};
    d.objects = *group;
    d.geometry.name = "depth batch";
    d.geometry.bounds = world[size_t(group->front())];
    for (int i : *group) {
      const Object& o = scene.objects[size_t(i)];
      append_placed_positions(d.geometry, scene.meshes[o.mesh], o.world);
      d.geometry.bounds = unite(d.geometry.bounds, world[size_t(i)]);
      d.member_radius = std::max(d.member_radius, radius_of(world[size_t(i)]));
    }
    out.depth_bounds.push(d.geometry.bounds);
  }
}

}  // namespace

StaticBatches build_static_batches(const Scene& scene, const StaticBatchSettings& settings) {
  StaticBatches out;
  out.geometry_revision = scene.geometry_revision;
  out.batch_of_object.assign(scene.objects.size(), -1);
  const std::vector<OwnList> own = own_list_reasons(scene);
  std::vector<Bounds> world(scene.objects.size());
  Bounds extent{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    world[i] = transform_bounds(scene.meshes[o.mesh].bounds, o.world);
    if (own[i] == OwnList::kNo) extent = unite(extent, world[i]);
  }
  if (extent.min.x > extent.max.x) return out;  // nothing to merge
  const glm::vec2 size(extent.max.x - extent.min.x, extent.max.z - extent.min.z);
  out.cell_size = settings.cell_size > 0.0f
                      ? settings.cell_size
                      : std::max(std::max(size.x, size.y) / kAutoCellsPerSide, kMinAutoCell);

  // Groups by (cell, material, has uvs), members in object order.
  using Key = std::tuple<int, int, int, bool>;
  std::map<Key, std::vector<int>> groups;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (own[i] != OwnList::kNo) continue;
    const Object& o = scene.objects[i];
    const Mesh& m = scene.meshes[o.mesh];
    const glm::vec3 c = world[i].center();
    const int cx = int(std::floor((c.x - extent.min.x) / out.cell_size));
    const int cz = int(std::floor((c.z - extent.min.z) / out.cell_size));
    const bool uvs = !m.uvs.empty() && m.uvs.size() == m.positions.size();
    groups[{cx, cz, o.material, uvs}].push_back(int(i));
  }
  // In the order of their first members: a batch is drawn where its first member would be, so
  // the draw order (what occludes what first) stays near the unbatched one. One alone keeps its
  // own list.
  for (const auto& [key, group] : by_first_member(groups, 2)) {
    const std::vector<int>& members = *group;
    StaticBatch& b = out.batches.emplace_back();
    b.cell = {std::get<0>(*key), std::get<1>(*key)};
    b.material = std::get<2>(*key);
    b.uvs = std::get<3>(*key);
    b.objects = members;
    b.geometry.name = "batch";
    b.geometry.bounds = world[size_t(members.front())];
    for (int i : members) {
      const Object& o = scene.objects[size_t(i)];
      append_placed(b.geometry, scene.meshes[o.mesh], o.world, b.uvs);
      b.geometry.bounds = unite(b.geometry.bounds, world[size_t(i)]);
      b.member_radius = std::max(b.member_radius, radius_of(world[size_t(i)]));
      out.batch_of_object[size_t(i)] = int(out.batches.size() - 1);
    }
    out.bounds.push(b.geometry.bounds);
  }
  build_depth_batches(scene, world, extent.min, out);
  return out;
}

}  // namespace twinlight::core
