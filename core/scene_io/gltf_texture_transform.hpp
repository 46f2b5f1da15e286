// gltf_texture_transform.hpp: KHR_texture_transform on a texture reference, as the affine map of
// texture coordinates the extension defines. The loader applies it to a primitive's TEXCOORD_0
// once, at load, so neither backend needs a texture matrix for it.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "core/scene_io/gltf_parse.hpp"

namespace twinlight::core {

struct UvTransform {
  glm::mat3 matrix{1.0f};  // (u', v', 1) = matrix * (u, v, 1)
  int tex_coord = -1;      // the extension's texCoord override, -1 where it has none
};

// nullopt where `info` carries no KHR_texture_transform. Throws GltfError naming `what` for a
// malformed one (a non-number, a wrong length, a value that is not finite).
std::optional<UvTransform> texture_transform(const tinygltf::ExtensionMap& extensions,
                                             const std::string& what);

}  // namespace twinlight::core
