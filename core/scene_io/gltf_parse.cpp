#include "core/scene_io/gltf_parse.hpp"
#include "core/base/error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>  // tinygltf's writer needs it even with TINYGLTF_NO_FS
#include <memory>
#include <utility>

// The one translation unit that compiles tinygltf (configured in gltf_parse.hpp): no image
// decoding, no file system. Everything it would read is read here first.
// tiny_gltf.h's implementation half sits outside its include guard.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include "core/scene_io/glb_container.hpp"
#include "core/scene_io/gltf_accessors.hpp"
#include "core/scene_io/uri_policy.hpp"

namespace twinlight::core {

void gltf_fail(std::string problem) {
  throw GltfError{std::move(problem)};
}

namespace {

using Json = nlohmann::json;

// Nesting deeper than this is refused before parsing: glTF needs a handful of levels, and both
// JSON parsers (ours and tinygltf's) build and destroy documents recursively.
constexpr int kMaxJsonDepth = 128;

// The extensions this loader implements, and so the only ones a file may list in
// extensionsRequired: quantized attributes, the sun from a directional light, texture coordinate
// transforms. Any other (Draco, meshopt, basisu, the KHR_materials_* family, whose looks a diffuse
// renderer does not draw) is refused when required, and ignored when only used.
constexpr std::string_view kImplementedExtensions[] = {"KHR_mesh_quantization",
                                                       "KHR_lights_punctual",
                                                       "KHR_texture_transform"};

std::string str(uint64_t n) {
  return std::to_string(n);
}

void check_depth(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        gltf_fail("JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels at byte " +
                  str(i));
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// A JSON number that is a whole count of bytes (glTF's byteLength).
uint64_t byte_count(const Json& j, const std::string& what) {
  if (j.is_number_unsigned()) return j.get<uint64_t>();
  if (j.is_number_float()) {
    double d = j.get<double>();
    if (d >= 0 && d <= 9007199254740992.0 && std::floor(d) == d) return static_cast<uint64_t>(d);
  }
  gltf_fail(what + " must be a non-negative integer, got " + j.dump());
}

// Reads a whole external file whose size must be `expected` bytes, checking the size on the open
// descriptor before allocating (the file cannot grow between the check and the read).
std::vector<unsigned char> read_exact(const std::string& file, uint64_t expected,
                                      const std::string& what) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
  const int fd = open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) gltf_fail(what + ": cannot open " + file + ": " + std::strerror(errno));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(fdopen(fd, "rb"), &std::fclose);
  if (!f) {
    close(fd);
    gltf_fail(what + ": cannot open " + file + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (fstat(fd, &st) != 0) gltf_fail(what + ": cannot stat " + file);
  if (!S_ISREG(st.st_mode)) gltf_fail(what + ": " + file + " is not a regular file");
  const uint64_t size = static_cast<uint64_t>(st.st_size);
  if (size != expected) {
    gltf_fail(what + ": " + file + " is " + str(size) + " bytes, " +
              (size > expected ? "larger" : "smaller") + " than its declared byteLength " +
              str(expected));
  }
  std::vector<unsigned char> data(size);
  if (size > 0 && std::fread(data.data(), 1, size, f.get()) != size) {
    gltf_fail(what + ": cannot read all of " + file);
  }
  return data;
}

class Prepass {
 public:
  Prepass(const std::string& model_dir, const LoadOptions& options, uint64_t used)
      : dir_(model_dir), options_(options), used_(used) {}

  // Loads every buffer and replaces each by a 1-byte data URI that tinygltf parses in no time;
  // the real bytes are swapped in after it.
  void take_buffers(Json& root, const std::optional<std::string_view>& bin) {
    auto it = root.find("buffers");
    if (it == root.end() || !it->is_array()) return;
    for (size_t i = 0; i < it->size(); ++i) {
      Json& b = (*it)[i];
      const std::string what = "buffer " + str(i);
      if (!b.is_object()) gltf_fail(what + " is not an object");
      auto len = b.find("byteLength");
      if (len == b.end()) gltf_fail(what + ": byteLength is missing");
      const uint64_t length = byte_count(*len, what + " byteLength");
      if (length == 0) gltf_fail(what + ": byteLength is 0");
      charge(length, what);
      auto uri = b.find("uri");
      if (uri != b.end() && !uri->is_string()) gltf_fail(what + ": uri is not a string");
      buffers_.push_back(uri == b.end()
                             ? from_bin(bin, length, i)
                             : from_uri(uri->get_ref<const std::string&>(), length, what));
      b["uri"] = "data:application/octet-stream;base64,AA==";
      b["byteLength"] = 1;
    }
  }

  // Describes every image and removes them from the document (see gltf_parse.hpp).
  void take_images(Json& root) {
    auto it = root.find("images");
    if (it == root.end()) return;
    if (!it->is_array()) gltf_fail("images is not an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const Json& j = (*it)[i];
      GltfImage image;
      image.label = "image " + str(i);
      if (!j.is_object()) gltf_fail(image.label + " is not an object");
      auto name = j.find("name");
      if (name != j.end() && name->is_string() && !name->get_ref<const std::string&>().empty()) {
        image.label += " '" + name->get<std::string>() + "'";
      }
      auto uri = j.find("uri");
      auto view = j.find("bufferView");
      if ((uri == j.end()) == (view == j.end())) {
        gltf_fail(image.label + " must have exactly one of uri and bufferView");
      }
      if (view != j.end()) {
        if (!view->is_number_integer()) gltf_fail(image.label + ": bufferView is not an integer");
        const int64_t v = view->get<int64_t>();
        if (v < 0 || v > INT32_MAX)
          gltf_fail(image.label + ": bufferView " + str(v) + " is invalid");
        image.buffer_view = static_cast<int>(v);
      } else {
        if (!uri->is_string()) gltf_fail(image.label + ": uri is not a string");
        const std::string& u = uri->get_ref<const std::string&>();
        if (is_data_uri(u)) {
          Result<uint64_t> size = data_uri_size(u);
          if (!size) gltf_fail(image.label + ": " + size.error().message);
          charge(*size, image.label);
          Result<std::vector<uint8_t>> bytes = decode_data_uri(u, nullptr);
          if (!bytes) gltf_fail(image.label + ": " + bytes.error().message);
          image.bytes = std::move(*bytes);
        } else {
          image.file = resolve(u, image.label);
        }
      }
      images_.push_back(std::move(image));
    }
    root.erase(it);
  }

  std::vector<std::vector<unsigned char>>& buffers() { return buffers_; }
  std::vector<GltfImage>& images() { return images_; }
  uint64_t used() const { return used_; }

 private:
  void charge(uint64_t bytes, const std::string& what) {
    if (bytes > options_.memory_cap_bytes - used_) {
      gltf_fail(what + ": " + str(bytes) + " bytes would take the model over its memory cap of " +
                str(options_.memory_cap_bytes) + " bytes (" + str(used_) + " already loaded)");
    }
    used_ += bytes;
  }

  std::string resolve(const std::string& uri, const std::string& what) {
    Result<std::string> file = resolve_external_uri(uri, dir_, options_.allow_outside_files);
    if (!file) gltf_fail(what + " uri '" + uri + "': " + file.error().message);
    return *file;
  }

  std::vector<unsigned char> from_bin(const std::optional<std::string_view>& bin, uint64_t length,
                                      size_t index) {
    const std::string what = "buffer " + str(index);
    if (index != 0 || !glb_)
      gltf_fail(what + " has no uri (only a GLB's first buffer may omit it)");
    if (!bin) gltf_fail(what + " refers to the GLB's BIN chunk, which the file does not have");
    // The chunk is padded to 4 bytes: it may be up to 3 bytes longer than the buffer.
    if (bin->size() < length || bin->size() - length > 3) {
      gltf_fail(what + ": byteLength " + str(length) + " does not match the GLB BIN chunk of " +
                str(bin->size()) + " bytes");
    }
    return std::vector<unsigned char>(bin->begin(), bin->begin() + static_cast<ptrdiff_t>(length));
  }

  std::vector<unsigned char> from_uri(const std::string& uri, uint64_t length,
                                      const std::string& what) {
    if (is_data_uri(uri)) {
      Result<uint64_t> size = data_uri_size(uri);
      if (!size) gltf_fail(what + ": " + size.error().message);
      if (*size != length) {
        gltf_fail(what + ": its data URI holds " + str(*size) + " bytes, byteLength says " +
                  str(length));
      }
      Result<std::vector<uint8_t>> bytes = decode_data_uri(uri, nullptr);
      if (!bytes) gltf_fail(what + ": " + bytes.error().message);
      return std::move(*bytes);
    }
    const std::string file = resolve(uri, what);
    return read_exact(file, length, what + " uri '" + uri + "'");
  }

 public:
  bool glb_ = false;

 private:
  std::string dir_;
  LoadOptions options_;
  uint64_t used_;
  std::vector<std::vector<unsigned char>> buffers_;
  std::vector<GltfImage> images_;
};

void check_required_extensions(const Json& root, bool* quantized) {
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    auto it = root.find(key);
    if (it == root.end()) continue;
    if (!it->is_array()) gltf_fail(std::string(key) + " is not an array");
    for (const Json& e : *it) {
      if (!e.is_string()) gltf_fail(std::string(key) + " holds a non-string");
      const std::string& name = e.get_ref<const std::string&>();
      if (name == "KHR_mesh_quantization") *quantized = true;
      if (std::string_view(key) != "extensionsRequired") continue;
      bool known = false;
      for (std::string_view k : kImplementedExtensions) known = known || name == k;
      if (!known) gltf_fail("requires extension " + name + ", which twinlight does not implement");
    }
  }
}

// tinygltf never touches the disk: every file was read above.
bool no_file_exists(const std::string&, void*) {
  return false;
}
std::string same_path(const std::string& p, void*) {
  return p;
}
bool no_read(std::vector<unsigned char>*, std::string* err, const std::string& p, void*) {
  if (err) *err += "twinlight reads no file through tinygltf: " + p;
  return false;
}
bool no_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

tinygltf::Model run_tinygltf(const std::string& json_text) {
  if (json_text.size() > UINT32_MAX) gltf_fail("the JSON is over 4 GiB");
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&no_file_exists, &same_path, &no_read, &no_write, nullptr});
  std::string err, warn;
  tinygltf::Model model;
  bool ok = loader.LoadASCIIFromString(&model, &err, &warn, json_text.data(),
                                       static_cast<unsigned int>(json_text.size()), "");
  if (!ok) gltf_fail(err.empty() ? "tinygltf could not read the file" : one_line(err));
  return model;
}

}  // namespace

GltfModel parse_gltf_model(std::string_view bytes, const std::string& path,
                           const std::string& model_dir, const LoadOptions& options) {
  const bool glb_suffix = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  std::string_view json_text = bytes;
  std::optional<std::string_view> bin;
  const bool glb = has_glb_magic(bytes) || glb_suffix;
  if (glb) {
    Result<GlbChunks> chunks = split_glb(bytes);
    if (!chunks) gltf_fail(chunks.error().message);
    json_text = chunks->json;
    bin = chunks->bin;
  }
  check_depth(json_text);
  Json root = Json::parse(json_text.begin(), json_text.end());  // throws parse_error
  if (!root.is_object())
    gltf_fail(std::string("the JSON is a ") + root.type_name() + ", not an object");
  GltfModel out;
  check_required_extensions(root, &out.quantized);
  Prepass pre(model_dir, options, bytes.size());
  pre.glb_ = glb;
  pre.take_buffers(root, bin);
  pre.take_images(root);
  out.model = run_tinygltf(root.dump());
  root = Json();
  if (out.model.buffers.size() != pre.buffers().size()) {
    gltf_fail("tinygltf read " + str(out.model.buffers.size()) + " buffers of " +
              str(pre.buffers().size()));
  }
  for (size_t i = 0; i < pre.buffers().size(); ++i) {
    out.model.buffers[i].data = std::move(pre.buffers()[i]);
  }
  out.images = std::move(pre.images());
  out.bytes_loaded = pre.used();
  check_views_and_accessors(out.model);
  return out;
}

}  // namespace twinlight::core
