// uri_policy.hpp: where a glTF's URIs (buffers, images) may point, and data URIs decoded. A model
// from the internet must not read the user's files into a picture, so an external URI resolves
// only inside the glTF's own folder: an absolute path, a `..` that leaves the folder (or a symlink
// that does), and a `file:` URI are refused unless the caller allows files outside. Other schemes
// (http:, ...) are never fetched. Problems are returned without the file name; callers prefix it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/error.hpp"

namespace twinlight::core {

bool is_data_uri(const std::string& uri);

// The path on disk that `uri` (percent-encoded, RFC 3986 relative reference) names, relative to
// `model_dir` (the folder of the .gltf/.glb; "" is the current folder).
Result<std::string> resolve_external_uri(const std::string& uri, const std::string& model_dir,
                                         bool allow_outside_files);

// The number of bytes a `data:...;base64,` URI decodes to, from its length alone (no allocation),
// or an error when it is not a base64 data URI.
Result<uint64_t> data_uri_size(const std::string& uri);
// Decodes a base64 data URI strictly (no stray characters); `mime` gets its media type.
Result<std::vector<uint8_t>> decode_data_uri(const std::string& uri, std::string* mime);

}  // namespace twinlight::core
