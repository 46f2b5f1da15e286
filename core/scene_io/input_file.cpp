#include "core/scene_io/input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace twinlight::core {

Result<std::string> read_input_file(const std::string& path, uint64_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return bad_input(path + ": no such file");
  if (ec) return bad_input(path + ": cannot read: " + ec.message());
  if (fs::is_directory(st)) return bad_input(path + ": is a directory, not a file");
  if (!fs::is_regular_file(st)) return bad_input(path + ": is not a regular file");
  uint64_t size = fs::file_size(path, ec);
  if (ec) return bad_input(path + ": cannot read: " + ec.message());
  if (size > max_bytes) {
    const bool mib = max_bytes % (1ull << 20) == 0;
    return bad_input(path + ": is " + std::to_string(size) + " bytes, over the limit of " +
                     std::to_string(mib ? max_bytes >> 20 : max_bytes) + (mib ? " MiB" : " bytes"));
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return bad_input(path + ": cannot open: " + std::strerror(errno));
  std::string data(size, '\0');
  size_t got = std::fread(data.data(), 1, data.size(), f);
  std::fclose(f);
  if (got != size)
    return bad_input(path + ": read " + std::to_string(got) + " of " + std::to_string(size) +
                     " bytes");
  return data;
}

}  // namespace twinlight::core
