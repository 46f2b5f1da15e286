// glb_container.hpp: the binary glTF container (a 12-byte header, then a JSON chunk and an
// optional BIN chunk), split and checked strictly before anything reads it. tinygltf 2.7 checks
// the BIN chunk's length without its 8-byte header and so may read past the end of a short file;
// here every length (header, chunks, their alignment, duplicates, order) is checked first.
#pragma once

#include <optional>
#include <string_view>

#include "core/base/error.hpp"

namespace twinlight::core {

struct GlbChunks {
  std::string_view json;
  std::optional<std::string_view> bin;  // absent when the file has no BIN chunk
};

bool has_glb_magic(std::string_view bytes);
// The views point into `bytes`. Errors say what is wrong, without the file name.
Result<GlbChunks> split_glb(std::string_view bytes);

}  // namespace twinlight::core
