#include "backend_legacy/display_lists.hpp"

#include "backend_legacy/base_color_textures.hpp"

namespace twinlight::legacy {
namespace {

enum class Attributes { kAll, kPositions };

// Lists base + i for meshes[i], with the vertex and normal arrays enabled around them (the vertex
// array alone for kPositions).
template <class MeshAt>
void compile(Gl14Device& d, GLuint base, size_t count, const MeshAt& mesh_at, Attributes attributes) {
  auto& gl = d.gl;
  const bool all = attributes == Attributes::kAll;
  gl.EnableClientState(GL_VERTEX_ARRAY);
  if (all) gl.EnableClientState(GL_NORMAL_ARRAY);
  for (size_t i = 0; i < count; ++i) {
    const core::Mesh& m = mesh_at(i);
    gl.VertexPointer(3, GL_FLOAT, 0, m.positions.data());
    if (all) gl.NormalPointer(GL_FLOAT, 0, m.normals.data());
    const bool uv = all && m.uvs.size() == m.positions.size();
    gl.ClientActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
    if (uv) {
      gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.TexCoordPointer(2, GL_FLOAT, 0, m.uvs.data());
    } else {
      gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    gl.ClientActiveTexture(GL_TEXTURE0);
    gl.NewList(base + GLuint(i), GL_COMPILE);
    gl.DrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.EndList();
  }
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  gl.ClientActiveTexture(GL_TEXTURE0 + kBaseColorUnit);
  gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.ClientActiveTexture(GL_TEXTURE0);
}

// Both kinds of list for each of `count` meshes: the full ones at base + i, the positions at
// base + count + i.
template <class MeshAt>
void compile_both(Gl14Device& d, GLuint base, size_t count, const MeshAt& mesh_at) {
  compile(d, base, count, mesh_at, Attributes::kAll);
  compile(d, base + GLuint(count), count, mesh_at, Attributes::kPositions);
}

}  // namespace

DisplayLists::~DisplayLists() {
  if (count_) d_.gl.DeleteLists(base_, 2 * count_);
  if (batch_count_) d_.gl.DeleteLists(batch_base_, batch_count_ + depth_batch_count_);
}

void DisplayLists::sync(const std::vector<core::Mesh>& meshes, uint64_t revision) {
  if (revision == revision_ && GLsizei(meshes.size()) == count_) return;
  auto& gl = d_.gl;
  if (count_) gl.DeleteLists(base_, 2 * count_);
  count_ = GLsizei(meshes.size());
  base_ = count_ ? gl.GenLists(2 * count_) : 0;
  compile_both(d_, base_, meshes.size(), [&](size_t i) -> const core::Mesh& { return meshes[i]; });
  revision_ = revision;
}

void DisplayLists::sync_batches(const std::shared_ptr<const core::StaticBatches>& batches) {
  if (batches == batches_) return;
  auto& gl = d_.gl;
  if (batch_count_) gl.DeleteLists(batch_base_, batch_count_ + depth_batch_count_);
  batches_ = batches;
  batch_count_ = batches ? GLsizei(batches->batches.size()) : 0;
  depth_batch_count_ = batches ? GLsizei(batches->depth_batches.size()) : 0;
  batch_base_ = batch_count_ ? gl.GenLists(batch_count_ + depth_batch_count_) : 0;
  if (batch_count_) {
    compile(d_, batch_base_, batches->batches.size(),
            [&](size_t i) -> const core::Mesh& { return batches->batches[i].geometry; },
            Attributes::kAll);
    compile(d_, batch_base_ + GLuint(batch_count_), batches->depth_batches.size(),
            [&](size_t i) -> const core::Mesh& { return batches->depth_batches[i].geometry; },
            Attributes::kPositions);
  }
}

}  // namespace twinlight::legacy
