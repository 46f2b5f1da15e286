// static_batches.hpp: the legacy path's merged draws. Objects that need no state of their own
// (batch_eligibility.hpp) are grouped by spatial cell (a square of the ground plane, XZ) and by
// material, and each group's meshes are merged in world space into one mesh: one display list a
// group instead of one call a member. Scene-static: built once per geometry revision
// (static_batch_cache.hpp); which batches a frame draws is batch_culling.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/culling.hpp"
#include "core/base/scene.hpp"

namespace twinlight::core {

struct StaticBatchSettings {
  bool enabled = true;     // false: every object draws its own list (the reference to compare)
  float cell_size = 0.0f;  // metres a cell's side; 0: the batched objects' extent / 4, >= 32 m
};

struct StaticBatch {
  int material = 0;
  bool uvs = false;  // the members' meshes have TEXCOORD_0 (a texture is sampled only then)
  glm::ivec2 cell{0};
  std::vector<int> objects;  // ascending: the order they would be drawn one by one
  float member_radius = 0.0f;  // the largest member's bounding-sphere radius (contribution culling)
  Mesh geometry;             // world space; bounds are the union of the members' world boxes
};

// The sun map's merged draws (positions only): every batched object once more, grouped by size and
// cell without regard to material, which a depth map never reads. Members are classed by the
// octave of their radius, and small classes sit in small cells, so the contribution rule leaves
// out far small members nearly one by one where a material batch spans a whole cell.
struct DepthBatch {
  int octave = 0;      // floor(log2(radius)) of its members
  glm::ivec2 cell{0};  // in cells of the octave's side
  std::vector<int> objects;    // ascending
  float member_radius = 0.0f;  // the largest member's bounding-sphere radius
  Mesh geometry;               // world-space positions and triangles only; bounds as above
};

struct StaticBatches {
  uint64_t geometry_revision = 0;
  float cell_size = 0.0f;
  std::vector<StaticBatch> batches;  // by their first member
  std::vector<int> batch_of_object;  // per object: its batch, or -1 (it keeps its own list)
  BoundsSoA bounds;                  // per batch, its geometry's world box: what culling tests
  std::vector<DepthBatch> depth_batches;
  BoundsSoA depth_bounds;  // per depth batch, its world box
  bool batched(int object) const { return batch_of_object[size_t(object)] >= 0; }
};

StaticBatches build_static_batches(const Scene& scene, const StaticBatchSettings& settings);

}  // namespace twinlight::core
