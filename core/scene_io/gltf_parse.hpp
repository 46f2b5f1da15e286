// gltf_parse.hpp: the bytes of a `.gltf` or `.glb` to a tinygltf::Model whose buffers are loaded
// and whose every buffer view and accessor is known to lie inside its data. tinygltf 2.7 parses but
// hardly validates, and it reads files and images by itself; here it only parses JSON:
//  - the GLB container is split and checked first (core/scene_io/glb_container.hpp);
//  - every buffer is loaded here, not by tinygltf: a data URI, the GLB's BIN chunk, or an external
//    file that the URI policy allows (core/scene_io/uri_policy.hpp), each checked against its declared
//    byteLength and the memory cap *before* anything is allocated;
//  - images are taken out of the JSON before tinygltf sees it (tinygltf 2.7 hands an image's
//    bufferView to its image loader without a bounds check) and described as GltfImage, decoded
//    later only when a material uses them;
//  - every bufferView, accessor and sparse substitution is then checked against the buffers.
// Also the internal error type of the glTF loader's files.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {

// A problem with the file, thrown inside the glTF loader only; load_gltf makes it an Error.
struct GltfError {
  std::string problem;
};
[[noreturn]] void gltf_fail(std::string problem);

// One glTF image, not decoded: where its encoded bytes are.
struct GltfImage {
  std::string label;           // "image 2 'wood'", for messages
  std::string file;            // an external file the URI policy allowed, or ""
  std::vector<uint8_t> bytes;  // a data URI, decoded
  int buffer_view = -1;        // or a buffer view of the model
};

struct GltfModel {
  tinygltf::Model model;
  std::vector<GltfImage> images;
  bool quantized = false;  // KHR_mesh_quantization is used: integer positions and normals allowed
  uint64_t bytes_loaded = 0;  // the file and its buffers, counted against the memory cap
};

// `path` names the file in messages; external URIs resolve from `model_dir`. Throws GltfError.
GltfModel parse_gltf_model(std::string_view bytes, const std::string& path,
                           const std::string& model_dir, const LoadOptions& options);

}  // namespace twinlight::core
