#include "core/scene_io/uri_policy.hpp"

#include <cctype>
#include <filesystem>
#include <string_view>

namespace twinlight::core {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kAllowHint = " (--allow-outside-files allows it)";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Result<std::string> percent_decode(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out.push_back(s[i]);
      continue;
    }
    int hi = i + 2 < s.size() ? hex_value(s[i + 1]) : -1;
    int lo = i + 2 < s.size() ? hex_value(s[i + 2]) : -1;
    if (hi < 0 || lo < 0)
      return bad_input("invalid percent-encoding at character " + std::to_string(i));
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  if (out.find('\0') != std::string::npos) return bad_input("contains a NUL character");
  return out;
}

// The scheme of an absolute URI ("file", "http"), or "" for a relative reference.
std::string scheme_of(const std::string& uri) {
  if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return "";
  for (size_t i = 1; i < uri.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(uri[i]);
    if (c == ':') return uri.substr(0, i);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return "";
  }
  return "";
}

// True when `p` (lexically normal) is `dir` or lies under it.
bool is_within(const fs::path& p, const fs::path& dir) {
  auto pi = p.begin();
  for (auto di = dir.begin(); di != dir.end(); ++di, ++pi) {
    if (di->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet
  if (c == '/' || c == '_') return 63;
  return -1;
}

struct DataUriParts {
  std::string mime;
  std::string_view payload;  // the base64 text
};

Result<DataUriParts> split_data_uri(const std::string& uri) {
  if (!is_data_uri(uri)) return bad_input("not a data URI");
  size_t comma = uri.find(',');
  if (comma == std::string::npos) return bad_input("data URI without a ','");
  std::string_view header(uri.data() + 5, comma - 5);
  constexpr std::string_view kBase64 = ";base64";
  if (header.size() < kBase64.size() || header.substr(header.size() - kBase64.size()) != kBase64) {
    return bad_input("data URI is not base64-encoded");
  }
  DataUriParts parts;
  parts.mime = std::string(header.substr(0, header.size() - kBase64.size()));
  parts.payload = std::string_view(uri).substr(comma + 1);
  return parts;
}

}  // namespace

bool is_data_uri(const std::string& uri) {
  return uri.size() >= 5 && uri.compare(0, 5, "data:") == 0;
}

Result<std::string> resolve_external_uri(const std::string& uri, const std::string& model_dir,
                                         bool allow_outside_files) {
  if (uri.empty()) return bad_input("empty URI");
  std::string scheme = scheme_of(uri);
  std::string rest = uri;
  if (!scheme.empty()) {
    std::string lower;
    for (char c : scheme)
      lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (lower != "file") return bad_input("URI scheme '" + scheme + "' is not supported");
    if (!allow_outside_files) {
      return bad_input("refused: a file: URI may point anywhere" + std::string(kAllowHint));
    }
    rest = uri.substr(scheme.size() + 1);
    if (rest.rfind("//localhost/", 0) == 0) {
      rest = rest.substr(11);
    } else if (rest.rfind("///", 0) == 0) {
      rest = rest.substr(2);
    } else if (rest.rfind("//", 0) == 0) {
      return bad_input("a file: URI on another host is not supported");
    }
  }
  Result<std::string> decoded = percent_decode(rest);
  if (!decoded) return decoded.error();
  const fs::path dir = fs::path(model_dir.empty() ? "." : model_dir);
  const fs::path rel = fs::path(*decoded);
  if (rel.is_absolute()) {
    if (!allow_outside_files) {
      return bad_input("refused: an absolute path is outside the model's folder" +
                       std::string(kAllowHint));
    }
    return rel.lexically_normal().string();
  }
  const fs::path normal = rel.lexically_normal();
  if (!normal.empty() && *normal.begin() == "..") {
    if (!allow_outside_files) {
      return bad_input("refused: '..' leaves the model's folder" + std::string(kAllowHint));
    }
    return (dir / rel).lexically_normal().string();
  }
  const fs::path target = (dir / normal).lexically_normal();
  if (!allow_outside_files) {
    // A symlink inside the folder may still lead out of it: compare the real paths.
    std::error_code ec1, ec2;
    fs::path real_dir = fs::weakly_canonical(dir, ec1);
    fs::path real_target = fs::weakly_canonical(target, ec2);
    if (!ec1 && !ec2 && !is_within(real_target, real_dir)) {
      return bad_input("refused: it resolves to " + real_target.string() +
                       ", outside the model's folder" + std::string(kAllowHint));
    }
  }
  return target.string();
}

Result<uint64_t> data_uri_size(const std::string& uri) {
  Result<DataUriParts> parts = split_data_uri(uri);
  if (!parts) return parts.error();
  std::string_view p = parts->payload;
  size_t n = p.size();
  while (n > 0 && p[n - 1] == '=') --n;
  if (p.size() - n > 2) return bad_input("data URI has too much base64 padding");
  if (n % 4 == 1) return bad_input("data URI has a truncated base64 payload");
  return static_cast<uint64_t>(n / 4) * 3 + (n % 4 == 0 ? 0 : n % 4 - 1);
}

Result<std::vector<uint8_t>> decode_data_uri(const std::string& uri, std::string* mime) {
  Result<DataUriParts> parts = split_data_uri(uri);
  if (!parts) return parts.error();
  Result<uint64_t> size = data_uri_size(uri);
  if (!size) return size.error();
  std::string_view p = parts->payload;
  size_t n = p.size();
  while (n > 0 && p[n - 1] == '=') --n;
  std::vector<uint8_t> out;
  out.reserve(*size);
  uint32_t bits = 0;
  int nbits = 0;
  for (size_t i = 0; i < n; ++i) {
    int v = base64_value(static_cast<unsigned char>(p[i]));
    if (v < 0) return bad_input("data URI has a non-base64 character at " + std::to_string(i));
    bits = (bits << 6) | static_cast<uint32_t>(v);
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      out.push_back(static_cast<uint8_t>((bits >> nbits) & 0xFF));
    }
  }
  if (mime) *mime = parts->mime;
  return out;
}

}  // namespace twinlight::core
