#include "backend_modern/mesh_cache.hpp"

#include <algorithm>

namespace twinlight::modern {
namespace {
constexpr GLuint kFloats = 8;  // position 3, normal 3, uv 2
}  // namespace

MeshCache::~MeshCache() {
  release();
  d_.gl.DeleteVertexArrays(1, &vao_);
  d_.gl.DeleteBuffers(1, &slots_);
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
    // The draw's slot: one uint per instance, so a command's baseInstance selects it.
    gl.EnableVertexArrayAttrib(vao_, 3);
    gl.VertexArrayAttribIFormat(vao_, 3, 1, GL_UNSIGNED_INT, 0);
    gl.VertexArrayAttribBinding(vao_, 3, 1);
    gl.VertexArrayBindingDivisor(vao_, 1, 1);
  }
  gl.VertexArrayVertexBuffer(vao_, 0, vbo_, 0, kFloats * sizeof(float));
  gl.VertexArrayElementBuffer(vao_, ibo_);
  revision_ = revision;
}

void MeshCache::ensure_slots(size_t n) {
  n = std::max<size_t>(n, 1);
  if (slots_ && n <= slot_count_) return;
  auto& gl = d_.gl;
  gl.DeleteBuffers(1, &slots_);
  slot_count_ = std::max(n, slot_count_ * 2);
  std::vector<uint32_t> ids(slot_count_);
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = uint32_t(i);
  gl.CreateBuffers(1, &slots_);
  gl.NamedBufferStorage(slots_, GLsizeiptr(ids.size() * sizeof(uint32_t)), ids.data(), 0);
  gl.VertexArrayVertexBuffer(vao_, 1, slots_, 0, sizeof(uint32_t));
}

void MeshCache::draw(int mesh) const {
  const GpuMesh& m = meshes_[mesh];
  d_.gl.DrawElementsBaseVertex(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(uintptr_t(m.first_index) * 4),
                               m.base_vertex);
}

}  // namespace twinlight::modern
