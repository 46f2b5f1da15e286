// display_lists.hpp: each mesh compiled once into a GL display list (positions and normals from
// client arrays, dereferenced at compile time), as the Wii's GX draws from display lists.
// TEXCOORD_0 goes to texture unit kBaseColorUnit (base_color_textures.hpp), where a mesh has it.
#pragma once

#include <vector>

#include "backend_legacy/gl14_device.hpp"
#include "core/base/scene.hpp"

namespace twinlight::legacy {

class DisplayLists {
 public:
  explicit DisplayLists(Gl14Device& d) : d_(d) {}
  ~DisplayLists();
  void sync(const std::vector<core::Mesh>& meshes, uint64_t revision);
  void call(int mesh) const { d_.gl.CallList(base_ + GLuint(mesh)); }

 private:
  Gl14Device& d_;
  GLuint base_ = 0;
  GLsizei count_ = 0;
  uint64_t revision_ = 0;
};

}  // namespace twinlight::legacy
