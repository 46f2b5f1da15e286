// gltf_primitive.hpp: one glTF mesh primitive to a Mesh of triangle lists: attributes in every
// format glTF (and KHR_mesh_quantization) allows, strips and fans as lists, flat normals where the
// file has none, and the rest pose of its morph targets.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/base/scene.hpp"
#include "core/scene_io/gltf_parse.hpp"

namespace twinlight::core {

// Triangles, strips and fans; not points or lines.
bool draws_triangles(int mode);

// nullopt for points and lines, which the renderer does not draw, and for primitives without
// POSITION, which glTF says to skip. `weights` are the morph targets' default weights (empty: the
// base pose). Throws GltfError naming `what` for anything malformed.
std::optional<Mesh> convert_primitive(const GltfModel& g, const tinygltf::Primitive& p,
                                      std::span<const double> weights, const std::string& what,
                                      uint64_t cap);

}  // namespace twinlight::core
