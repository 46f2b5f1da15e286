// display_lists.hpp: each mesh compiled once into a GL display list (positions and normals from
// client arrays, dereferenced at compile time), as the Wii's GX draws from display lists; and
// each legacy batch's merged world-space mesh (core/plan/static_batches.hpp) the same way, and the
// sun map's depth batches by their positions.
// TEXCOORD_0 goes to texture unit kBaseColorUnit (base_color_textures.hpp), where a mesh has it.
// Each mesh also has a list of its positions alone, for the depth-only shadow maps: on llvmpipe the
// sun map of the 400-block town took 3-6 ms less without the normals and texture coordinates
// (docs/performance.md, "The legacy main in one pass").
#pragma once

#include <memory>
#include <vector>

#include "backend_legacy/gl14_device.hpp"
#include "core/base/scene.hpp"
#include "core/plan/static_batches.hpp"

namespace twinlight::legacy {

class DisplayLists {
 public:
  explicit DisplayLists(Gl14Device& d) : d_(d) {}
  ~DisplayLists();
  DisplayLists(const DisplayLists&) = delete;
  DisplayLists& operator=(const DisplayLists&) = delete;
  void sync(const std::vector<core::Mesh>& meshes, uint64_t revision);
  // Compiles `batches` when they are not the ones compiled (null: frees the batch lists). Held,
  // so that a new set can never reuse the old one's address.
  void sync_batches(const std::shared_ptr<const core::StaticBatches>& batches);
  GLuint mesh_list(int mesh) const { return base_ + GLuint(mesh); }
  GLuint batch_list(int batch) const { return batch_base_ + GLuint(batch); }
  GLuint mesh_depth_list(int mesh) const { return base_ + GLuint(count_) + GLuint(mesh); }
  // The sun map's depth batches (core::DepthBatch), positions only.
  GLuint depth_batch_list(int depth_batch) const {
    return batch_base_ + GLuint(batch_count_) + GLuint(depth_batch);
  }
  void call(int mesh) const { d_.gl.CallList(mesh_list(mesh)); }
  void call_batch(int batch) const { d_.gl.CallList(batch_list(batch)); }

 private:
  Gl14Device& d_;
  GLuint base_ = 0;
  GLsizei count_ = 0;
  uint64_t revision_ = 0;
  std::shared_ptr<const core::StaticBatches> batches_;
  GLuint batch_base_ = 0;
  GLsizei batch_count_ = 0, depth_batch_count_ = 0;
};

}  // namespace twinlight::legacy
