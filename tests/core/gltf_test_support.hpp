// gltf_test_support.hpp: what the glTF loader's tests share: the asset folders, the tests' own
// reading of a glTF's JSON, load_ok / load_error, and SmallGltf, a tiny glTF written per test.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "core/scene_io/gltf_loader.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace gltf_test {

namespace fs = std::filesystem;
using Json = nlohmann::json;

inline const std::string kModels = TWINLIGHT_ASSETS "/models/";
inline const std::string kMalformed = TWINLIGHT_ASSETS "/malformed/";

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON of a .gltf, or of a .glb's first chunk: the test's own reading of the file, to check
// the loader against.
inline Json gltf_json(const std::string& path) {
  std::string bytes = read_bytes(path);
  if (bytes.compare(0, 4, "glTF") != 0) return Json::parse(bytes);
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return Json::parse(bytes.substr(20, length));
}

inline glm::vec3 vec3_of(const Json& j) {
  return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
}

inline void expect_near3(const glm::vec3& a, const glm::vec3& b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

inline core::Scene load_ok(const std::string& path, const core::LoadOptions& options = {}) {
  core::Result<core::Scene> r = core::load_gltf(path, options);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(*r) : core::Scene{};
}

inline std::string load_error(const std::string& path, const core::LoadOptions& options = {}) {
  core::Result<core::Scene> r = core::load_gltf(path, options);
  EXPECT_FALSE(r.ok()) << path << " should not load";
  if (r.ok()) return "";
  const std::string& m = r.error().message;
  std::printf("  error: %s\n", m.c_str());
  EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << "starts with the file: " << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
  return m;
}

inline void expect_unit_normals(const core::Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (const glm::vec3& n : mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// A small glTF written by the tests: 4 positions, then the same 2 triangles as u8, u16 and u32
// indices, in one data-URI buffer. Tests change the JSON to make the case they need.
class SmallGltf : public ::testing::Test {
 protected:
  static inline const glm::vec3 kP[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  static constexpr uint32_t kIndices[6] = {0, 1, 2, 0, 3, 1};

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("twinlight_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    model_ = Json::parse(R"({
      "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"name": "corner", "mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2]}],
      "meshes": [{"name": "two_triangles", "primitives": [{"attributes": {"POSITION": 0},
                                                          "indices": 1}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 1, "componentType": 5121, "count": 6, "type": "SCALAR"},
        {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
        {"bufferView": 3, "componentType": 5125, "count": 6, "type": "SCALAR"}],
      "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 48},
        {"buffer": 0, "byteOffset": 48, "byteLength": 6},
        {"buffer": 0, "byteOffset": 56, "byteLength": 12},
        {"buffer": 0, "byteOffset": 68, "byteLength": 24}],
      "buffers": [{"byteLength": 92}]})");
    model_["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(buffer());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string buffer() {
    std::string b(reinterpret_cast<const char*>(kP), sizeof kP);
    for (uint32_t i : kIndices) b.push_back(static_cast<char>(i));
    b.append(2, '\0');
    for (uint32_t i : kIndices) b.append(reinterpret_cast<const char*>(&i), 2);
    b.append(reinterpret_cast<const char*>(kIndices), sizeof kIndices);
    return b;
  }

  static std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
      uint32_t n = static_cast<uint8_t>(in[i]) << 16;
      if (i + 1 < in.size()) n |= static_cast<uint8_t>(in[i + 1]) << 8;
      if (i + 2 < in.size()) n |= static_cast<uint8_t>(in[i + 2]);
      out += k[(n >> 18) & 63];
      out += k[(n >> 12) & 63];
      out += i + 1 < in.size() ? k[(n >> 6) & 63] : '=';
      out += i + 2 < in.size() ? k[n & 63] : '=';
    }
    return out;
  }

  std::string write(const std::string& name = "small.gltf") {
    std::ofstream(dir_ / name) << model_.dump(1);
    return (dir_ / name).string();
  }

  Json& prim() { return model_["meshes"][0]["primitives"][0]; }

  // Appends `bytes` (padded to 4) to buffer 0 as a new bufferView; returns the view's index.
  int add_view(const std::string& bytes, int stride = 0) {
    if (bin_.empty()) bin_ = buffer();
    while (bin_.size() % 4 != 0) bin_.push_back('\0');
    Json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
    if (stride) view["byteStride"] = stride;
    bin_ += bytes;
    model_["bufferViews"].push_back(view);
    model_["buffers"][0]["byteLength"] = bin_.size();
    model_["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin_);
    return static_cast<int>(model_["bufferViews"].size() - 1);
  }
  int add_accessor(Json accessor) {
    model_["accessors"].push_back(std::move(accessor));
    return static_cast<int>(model_["accessors"].size() - 1);
  }
  template <class T>
  static std::string bytes_of(std::initializer_list<T> values) {
    std::string b;
    for (T v : values) b.append(reinterpret_cast<const char*>(&v), sizeof v);
    return b;
  }

  fs::path dir_;
  Json model_;
  std::string bin_;  // buffer 0 once add_view has grown it
};

}  // namespace gltf_test
