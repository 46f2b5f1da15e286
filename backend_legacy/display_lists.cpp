#include "backend_legacy/display_lists.hpp"

namespace legacy {

DisplayLists::~DisplayLists() {
  if (count_) d_.gl.DeleteLists(base_, count_);
}

void DisplayLists::sync(const std::vector<core::Mesh>& meshes, uint64_t revision) {
  if (revision == revision_ && GLsizei(meshes.size()) == count_) return;
  auto& gl = d_.gl;
  if (count_) gl.DeleteLists(base_, count_);
  count_ = GLsizei(meshes.size());
  base_ = count_ ? gl.GenLists(count_) : 0;
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  for (size_t i = 0; i < meshes.size(); ++i) {
    const core::Mesh& m = meshes[i];
    gl.VertexPointer(3, GL_FLOAT, 0, m.positions.data());
    gl.NormalPointer(GL_FLOAT, 0, m.normals.data());
    gl.NewList(base_ + GLuint(i), GL_COMPILE);
    gl.DrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.EndList();
  }
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  revision_ = revision;
}

}  // namespace legacy
