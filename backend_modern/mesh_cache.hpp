// mesh_cache.hpp: the scene's meshes in one vertex/index arena (one VBO, one IBO, one VAO:
// interleaved position, normal and TEXCOORD_0 — zero where a mesh has none —, 32-bit indices,
// each mesh's indices relative to its own first vertex), uploaded once per geometry revision of
// the plan. One VAO for every mesh is what lets a pass draw them all in one multi-draw call.
// Attribute locations: 0 position, 1 normal, 2 uv (binding 0); 3-15 are the per-draw data,
// one element per instance (binding 1), which DrawStream attaches.
#pragma once

#include <cstdint>
#include <vector>

#include "backend_modern/gl_device.hpp"
#include "core/base/scene.hpp"

namespace twinlight::modern {

// Where one mesh lies in the arena.
struct GpuMesh {
  GLsizei index_count = 0;
  GLuint first_index = 0;  // into the IBO, in indices
  GLint base_vertex = 0;   // into the VBO, in vertices
};

class MeshCache {
 public:
  explicit MeshCache(GlDevice& d) : d_(d) {}
  ~MeshCache();
  void sync(const std::vector<core::Mesh>& meshes, uint64_t revision);
  const GpuMesh& at(int mesh) const { return meshes_[mesh]; }
  GLuint vao() const { return vao_; }
  // One mesh, the per-object way (the VAO must be bound).
  void draw(int mesh) const;

 private:
  void release();
  GlDevice& d_;
  std::vector<GpuMesh> meshes_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  uint64_t revision_ = 0;
};

}  // namespace twinlight::modern
