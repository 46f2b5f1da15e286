#include "core/base/closed_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <mutex>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace twinlight::core {
namespace {

// Positions closer than this fraction of the mesh's extent are one vertex: a seam's or a shared
// edge's copies, computed along different paths, differ in their last bits. A crack this narrow
// casts nothing a map's texel could hold.
constexpr float kWeld = 1e-5f;

struct CellHash {
  size_t operator()(const glm::ivec3& c) const {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 3; ++i) h = (h ^ uint32_t(c[i])) * 0xBF58476D1CE4E5B9ull;
    return size_t(h ^ (h >> 31));
  }
};

// One id per distinct position: a vertex joins one already seen within `weld` on every axis.
// Cells are counted from `origin` (the mesh's box corner), so they stay within 1 / kWeld a side.
class Welder {
 public:
  Welder(const glm::vec3& origin, float weld) : origin_(origin), weld_(weld) {}
  uint32_t id(const glm::vec3& p) {
    const glm::ivec3 c(glm::round((p - origin_) / weld_));
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(c + glm::ivec3(dx, dy, dz));
          if (it == cells_.end()) continue;
          for (uint32_t v : it->second)
            if (glm::all(glm::lessThanEqual(glm::abs(where[v] - p), glm::vec3(weld_)))) return v;
        }
    cells_[c].push_back(uint32_t(where.size()));
    where.push_back(p);
    return uint32_t(where.size() - 1);
  }
  std::vector<glm::vec3> where;  // each id's position

 private:
  glm::vec3 origin_;
  float weld_;
  std::unordered_map<glm::ivec3, std::vector<uint32_t>, CellHash> cells_;
};

uint32_t find(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

bool closed_outward(const Mesh& mesh) {
  // The box from the positions themselves: a stale Mesh::bounds must not put one outside it.
  Bounds box{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const glm::vec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  const glm::vec3 extent = box.max - box.min;
  const float size = std::max({extent.x, extent.y, extent.z});
  if (!(size > 0.0f) || !std::isfinite(size)) return false;
  Welder welder(box.min, kWeld * size);
  std::vector<uint32_t> id(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) id[v] = welder.id(mesh.positions[v]);
  const std::vector<glm::vec3>& where = welder.where;
  // Per undirected edge: the triangles crossing it from the lower id to the higher, less those
  // crossing it the other way.
  std::unordered_map<uint64_t, int> edges;
  edges.reserve(mesh.indices.size());
  std::vector<uint32_t> parent(where.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::array<uint32_t, 3>> triangles;  // by welded ids, the degenerate left out
  triangles.reserve(mesh.indices.size() / 3);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    if (mesh.indices[t] >= id.size() || mesh.indices[t + 1] >= id.size() ||
        mesh.indices[t + 2] >= id.size())
      return false;
    const uint32_t v[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
    triangles.push_back({v[0], v[1], v[2]});
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = v[e], b = v[(e + 1) % 3];
      if (a < b) {
        ++edges[uint64_t(a) << 32 | b];
      } else {
        --edges[uint64_t(b) << 32 | a];
      }
      parent[find(parent, a)] = find(parent, b);
    }
  }
  if (triangles.empty()) return false;
  for (const auto& [edge, balance] : edges)
    if (balance != 0) return false;
  // Six times each connected part's signed volume (the divergence theorem over its triangles).
  std::unordered_map<uint32_t, double> volume;
  for (const std::array<uint32_t, 3>& v : triangles) {
    const glm::dvec3 p0(where[v[0]]), p1(where[v[1]]), p2(where[v[2]]);
    volume[find(parent, v[0])] += glm::dot(p0, glm::cross(p1, p2));
  }
  for (const auto& [part, v6] : volume)
    if (!(v6 > 0.0)) return false;
  return true;
}

std::shared_ptr<const std::vector<uint8_t>> cached_closed_meshes(const Scene& scene) {
  // Two scenes' worth, as the static batches keep: a test or tool alternating between two scenes
  // does not recompute every frame.
  static std::mutex mutex;
  static std::deque<std::pair<std::pair<uint64_t, size_t>, std::shared_ptr<const std::vector<uint8_t>>>>
      kept;
  const std::pair<uint64_t, size_t> key{scene.geometry_revision, scene.meshes.size()};
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, flags] : kept)
      if (k == key) return flags;
  }
  auto flags = std::make_shared<std::vector<uint8_t>>(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) (*flags)[m] = closed_outward(scene.meshes[m]);
  std::lock_guard<std::mutex> lock(mutex);
  kept.emplace_front(key, flags);
  if (kept.size() > 2) kept.pop_back();
  return flags;
}

}  // namespace twinlight::core
