// mesh_cache.hpp: the scene's meshes in GL buffers (interleaved position, normal and TEXCOORD_0 —
// zero where a mesh has none —, 32-bit indices), uploaded once per geometry revision of the plan.
// Attribute locations: 0 position, 1 normal, 2 uv.
#pragma once

#include <vector>

#include "backend_modern/gl_device.hpp"
#include "core/base/scene.hpp"

namespace twinlight::modern {

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
};

class MeshCache {
 public:
  explicit MeshCache(GlDevice& d) : d_(d) {}
  ~MeshCache();
  void sync(const std::vector<core::Mesh>& meshes, uint64_t revision);
  const GpuMesh& at(int mesh) const { return meshes_[mesh]; }

 private:
  void release();
  GlDevice& d_;
  std::vector<GpuMesh> meshes_;
  uint64_t revision_ = 0;
};

}  // namespace twinlight::modern
