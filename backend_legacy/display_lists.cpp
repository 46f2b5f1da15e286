#include "backend_legacy/display_lists.hpp"

#include "backend_legacy/base_color_textures.hpp"

namespace twinlight::legacy {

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
    const bool uv = m.uvs.size() == m.positions.size();
    gl.ClientActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
    if (uv) {
      gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.TexCoordPointer(2, GL_FLOAT, 0, m.uvs.data());
    } else {
      gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    gl.ClientActiveTexture(GL_TEXTURE0);
    gl.NewList(base_ + GLuint(i), GL_COMPILE);
    gl.DrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.EndList();
  }
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.ClientActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
  gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.ClientActiveTexture(GL_TEXTURE0);
  revision_ = revision;
}

}  // namespace twinlight::legacy
