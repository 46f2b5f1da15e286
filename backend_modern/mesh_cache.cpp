#include "backend_modern/mesh_cache.hpp"

namespace twinlight::modern {
namespace {
constexpr GLuint kFloats = 8;  // position 3, normal 3, uv 2
}  // namespace

MeshCache::~MeshCache() {
  release();
}

void MeshCache::release() {
  for (GpuMesh& m : meshes_) {
    d_.gl.DeleteVertexArrays(1, &m.vao);
    d_.gl.DeleteBuffers(1, &m.vbo);
    d_.gl.DeleteBuffers(1, &m.ibo);
  }
  meshes_.clear();
}

void MeshCache::sync(const std::vector<core::Mesh>& meshes, uint64_t revision) {
  if (revision == revision_ && meshes.size() == meshes_.size()) return;
  release();
  auto& gl = d_.gl;
  for (const core::Mesh& mesh : meshes) {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.positions.size() * kFloats);
    const bool has_uv = mesh.uvs.size() == mesh.positions.size();
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 &p = mesh.positions[i], &n = mesh.normals[i];
      const glm::vec2 uv = has_uv ? mesh.uvs[i] : glm::vec2(0.0f);
      interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y});
    }
    GpuMesh g;
    gl.CreateBuffers(1, &g.vbo);
    gl.NamedBufferStorage(g.vbo, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(),
                          0);
    gl.CreateBuffers(1, &g.ibo);
    gl.NamedBufferStorage(g.ibo, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                          mesh.indices.data(), 0);
    gl.CreateVertexArrays(1, &g.vao);
    gl.VertexArrayVertexBuffer(g.vao, 0, g.vbo, 0, kFloats * sizeof(float));
    gl.VertexArrayElementBuffer(g.vao, g.ibo);
    for (GLuint a = 0; a < 3; ++a) {
      gl.EnableVertexArrayAttrib(g.vao, a);
      gl.VertexArrayAttribFormat(g.vao, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE,
                                 a * 3 * sizeof(float));
      gl.VertexArrayAttribBinding(g.vao, a, 0);
    }
    g.index_count = GLsizei(mesh.indices.size());
    meshes_.push_back(g);
  }
  revision_ = revision;
}

}  // namespace twinlight::modern
