#include "backend_modern/mesh_cache.hpp"

namespace twinlight::modern {
namespace {
constexpr GLuint kFloats = 8;  // position 3, normal 3, uv 2
}  // namespace

MeshCache::~MeshCache() {
  release();
  d_.gl.DeleteVertexArrays(1, &vao_);
}

void MeshCache::release() {
  d_.gl.DeleteBuffers(1, &vbo_);
  d_.gl.DeleteBuffers(1, &ibo_);
  vbo_ = ibo_ = 0;
  meshes_.clear();
}

void MeshCache::sync(const std::vector<core::Mesh>& meshes, uint64_t revision) {
  if (vao_ && revision == revision_ && meshes.size() == meshes_.size()) return;
  release();
  auto& gl = d_.gl;
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  for (const core::Mesh& mesh : meshes) {
    GpuMesh g;
    g.index_count = GLsizei(mesh.indices.size());
    g.first_index = GLuint(indices.size());
    g.base_vertex = GLint(vertices.size() / kFloats);
    const bool has_uv = mesh.uvs.size() == mesh.positions.size();
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 &p = mesh.positions[i], &n = mesh.normals[i];
      const glm::vec2 uv = has_uv ? mesh.uvs[i] : glm::vec2(0.0f);
      vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y});
    }
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    meshes_.push_back(g);
  }
  // Zero-sized storage is an error: an empty scene still gets one float and one index.
  if (vertices.empty()) vertices.assign(kFloats, 0.0f);
  if (indices.empty()) indices.push_back(0);
  gl.CreateBuffers(1, &vbo_);
  gl.NamedBufferStorage(vbo_, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), 0);
  gl.CreateBuffers(1, &ibo_);
  gl.NamedBufferStorage(ibo_, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), 0);
  if (!vao_) {
    gl.CreateVertexArrays(1, &vao_);
    for (GLuint a = 0; a < 3; ++a) {
      gl.EnableVertexArrayAttrib(vao_, a);
      gl.VertexArrayAttribFormat(vao_, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE,
                                 a * 3 * sizeof(float));
      gl.VertexArrayAttribBinding(vao_, a, 0);
    }
  }
  gl.VertexArrayVertexBuffer(vao_, 0, vbo_, 0, kFloats * sizeof(float));
  gl.VertexArrayElementBuffer(vao_, ibo_);
  revision_ = revision;
}

void MeshCache::draw(int mesh) const {
  const GpuMesh& m = meshes_[mesh];
  d_.gl.DrawElementsBaseVertex(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(uintptr_t(m.first_index) * 4),
                               m.base_vertex);
}

}  // namespace twinlight::modern
