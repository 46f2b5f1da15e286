// input_file.hpp: reading a user's file whole, with a clear error for each way it can fail.
// Shared by the scene-file and glTF loaders.
#pragma once

#include <cstdint>
#include <string>

#include "core/base/error.hpp"

namespace twinlight::core {

// The whole of a regular file, or an error `<path>: <problem>` when it is missing, a directory,
// unreadable or larger than `max_bytes`.
Result<std::string> read_input_file(const std::string& path, uint64_t max_bytes);

}  // namespace twinlight::core
