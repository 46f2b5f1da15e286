// Tests of what the glTF loader reads beyond plain float meshes: quantized (normalised integer)
// components, sparse accessors, TEXCOORD_0, base colour textures (file, data URI, GLB buffer view)
// with their caps, KHR_lights_punctual as the sun, perspective cameras, and the notes for what is
// left out (skins, animations).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "core/scene_io/gltf_loader.hpp"
#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "core/scene_io/texture_decode.hpp"
#include "core/scene_io/uri_policy.hpp"
#include "gltf_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace gltf_test;

bool has_note(const core::Scene& s, const std::string& part) {
  for (const std::string& n : s.notes) {
    if (n.find(part) != std::string::npos) return true;
  }
  return false;
}

// A PNG of `w` x `h` RGBA pixels (r = 10 x, g = 20 y, b = 200, a = 255) as bytes.
std::string png_bytes(const fs::path& dir, int w, int h) {
  std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgba[(static_cast<size_t>(y) * w + x) * 4];
      p[0] = static_cast<uint8_t>(10 * x);
      p[1] = static_cast<uint8_t>(20 * y);
      p[2] = 200;
      p[3] = 255;
    }
  }
  const std::string path = (dir / "made.png").string();
  EXPECT_TRUE(core::write_png_rgba8(path, w, h, rgba).ok());
  std::string b = read_bytes(path);
  fs::remove(path);
  return b;
}

TEST_F(SmallGltf, quantized_positions_and_normals_are_normalised_as_gltf_says) {
  // Three positions as normalised shorts (stride 8), three normals as normalised bytes (stride 4).
  int pos_view =
      add_view(bytes_of<int16_t>({32767, 0, -32767, 0, -32768, 16384, 0, 0, 0, 0, 0, 0}), 8);
  int nrm_view = add_view(bytes_of<int8_t>({127, 0, 0, 0, 0, -128, 0, 0, 0, 0, 127, 0}), 4);
  int pos = add_accessor({{"bufferView", pos_view},
                          {"componentType", 5122},
                          {"normalized", true},
                          {"count", 3},
                          {"type", "VEC3"}});
  int nrm = add_accessor({{"bufferView", nrm_view},
                          {"componentType", 5120},
                          {"normalized", true},
                          {"count", 3},
                          {"type", "VEC3"}});
  prim() = {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}};
  // Without KHR_mesh_quantization, glTF 2.0 allows only float positions.
  EXPECT_NE(load_error(write()).find("POSITION (accessor 4) has unsupported component type 5122 "
                                     "(normalized)"),
            std::string::npos);
  model_["extensionsUsed"] = {"KHR_mesh_quantization"};
  model_["extensionsRequired"] = {"KHR_mesh_quantization"};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const core::Mesh& m = s.meshes[0];
  ASSERT_EQ(m.positions.size(), 3u);
  expect_near3(m.positions[0], {1.0f, 0.0f, -1.0f}, 1e-6f);
  // -32768 / 32767 is below -1 and clamps to -1; 16384 / 32767 = 0.500015.
  expect_near3(m.positions[1], {-1.0f, 16384.0f / 32767.0f, 0.0f}, 1e-6f);
  expect_near3(m.normals[0], {1, 0, 0}, 1e-6f);
  expect_near3(m.normals[1], {0, -1, 0}, 1e-6f);  // -128 clamps to -1
  expect_near3(m.normals[2], {0, 0, 1}, 1e-6f);
  std::printf("  position[1] = (%g %g %g)\n", m.positions[1].x, m.positions[1].y, m.positions[1].z);
  // Unnormalised unsigned shorts are taken as they are (a quantized mesh scales them by its node).
  int raw_view = add_view(bytes_of<uint16_t>({3, 0, 0, 0, 0, 5, 0, 0, 7, 9, 0, 0}), 8);
  int raw = add_accessor(
      {{"bufferView", raw_view}, {"componentType", 5123}, {"count", 3}, {"type", "VEC3"}});
  prim()["attributes"] = {{"POSITION", raw}};
  s = load_ok(write());
  expect_near3(s.meshes[0].positions[0], {3, 0, 0});  // un-indexed: flat normals, index order
  expect_near3(s.meshes[0].positions[1], {0, 5, 0});
  expect_near3(s.meshes[0].positions[2], {7, 9, 0});
  // Normals must be normalised bytes or shorts, even quantized.
  model_["accessors"][nrm]["normalized"] = false;
  prim()["attributes"] = {{"POSITION", pos}, {"NORMAL", nrm}};
  EXPECT_NE(load_error(write()).find("NORMAL (accessor 5) has unsupported component type 5120"),
            std::string::npos);
}

TEST_F(SmallGltf, sparse_accessor_substitutes_values_over_its_base) {
  int idx = add_view(bytes_of<uint8_t>({1, 3, 0, 0}));
  int val = add_view(bytes_of<float>({5, 5, 5, 7, 7, 7}));
  model_["accessors"][0]["sparse"] = {{"count", 2},
                                      {"indices", {{"bufferView", idx}, {"componentType", 5121}}},
                                      {"values", {{"bufferView", val}}}};
  prim()["attributes"]["NORMAL"] = 0;  // keeps the mesh indexed: positions in their own order
  model_["accessors"][0]["sparse"]["indices"]["byteOffset"] = 0;
  // Position 0 is (0, 0, 0), which as a normal has no length: use a separate normal accessor.
  int nrm_view = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  prim()["attributes"]["NORMAL"] = add_accessor(
      {{"bufferView", nrm_view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const std::vector<glm::vec3>& p = s.meshes[0].positions;
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], kP[0]);
  EXPECT_EQ(p[1], glm::vec3(5));
  EXPECT_EQ(p[2], kP[2]);
  EXPECT_EQ(p[3], glm::vec3(7));
  // Without a buffer view the base is zeros.
  model_["accessors"][0].erase("bufferView");
  s = load_ok(write());
  EXPECT_EQ(s.meshes[0].positions[0], glm::vec3(0));
  EXPECT_EQ(s.meshes[0].positions[2], glm::vec3(0));
  EXPECT_EQ(s.meshes[0].positions[3], glm::vec3(7));
  std::printf("  sparse over zeros: (%g %g %g), (%g %g %g)\n", s.meshes[0].positions[1].x,
              s.meshes[0].positions[1].y, s.meshes[0].positions[1].z, s.meshes[0].positions[3].x,
              s.meshes[0].positions[3].y, s.meshes[0].positions[3].z);
  model_["accessors"][0]["bufferView"] = 0;
}

TEST_F(SmallGltf, bad_sparse_parts_are_errors_even_in_unused_accessors) {
  int idx = add_view(bytes_of<uint8_t>({1, 4, 0, 0}));
  int val = add_view(bytes_of<float>({5, 5, 5, 7, 7, 7}));
  Json sparse = {{"count", 2},
                 {"indices", {{"bufferView", idx}, {"componentType", 5121}}},
                 {"values", {{"bufferView", val}}}};
  // An accessor no mesh uses: the file is refused all the same.
  int unused = add_accessor({{"bufferView", 0},
                             {"componentType", 5126},
                             {"count", 4},
                             {"type", "VEC3"},
                             {"sparse", sparse}});
  EXPECT_NE(load_error(write()).find("accessor " + std::to_string(unused) +
                                     " sparse index 1 is 4, out of range for 4 elements"),
            std::string::npos);
  model_["accessors"][unused]["sparse"]["indices"]["bufferView"] =
      add_view(bytes_of<uint8_t>({3, 1, 0, 0}));
  EXPECT_NE(load_error(write()).find("sparse index 1 (1) does not increase"), std::string::npos);
  model_["accessors"][unused]["sparse"]["count"] = 5;
  EXPECT_NE(load_error(write()).find("sparse count 5 is not in [1, 4]"), std::string::npos);
  model_["accessors"][unused]["sparse"]["count"] = 2;
  model_["accessors"][unused]["sparse"]["values"]["byteOffset"] = 4;  // 4 + 24 > 24
  EXPECT_NE(load_error(write()).find("sparse values: 2 elements from offset 4 overrun bufferView"),
            std::string::npos);
  model_["accessors"][unused]["sparse"]["values"]["byteOffset"] = 0;
  model_["accessors"][unused]["sparse"]["indices"]["componentType"] = 5126;
  EXPECT_NE(load_error(write()).find("sparse indices have invalid component type 5126"),
            std::string::npos);
}

TEST_F(SmallGltf, texcoords_are_read_and_follow_the_flat_normal_unindexing) {
  const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.25f}};
  int view = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 0.5f, 0.25f}));
  prim()["attributes"]["TEXCOORD_0"] =
      add_accessor({{"bufferView", view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
  core::Scene s = load_ok(write());
  const core::Mesh& m = s.meshes[0];
  ASSERT_EQ(m.uvs.size(), 6u) << "un-indexed with the positions";
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m.positions[i], kP[kIndices[i]]);
    EXPECT_EQ(m.uvs[i], uv[kIndices[i]]) << i;
  }
  // Normalised unsigned bytes (stride 4, as glTF aligns vertex attributes): 255 -> 1, 51 -> 0.2.
  int ub = add_view(bytes_of<uint8_t>({0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 128, 51, 0, 0}), 4);
  prim()["attributes"]["TEXCOORD_0"] = add_accessor({{"bufferView", ub},
                                                     {"componentType", 5121},
                                                     {"normalized", true},
                                                     {"count", 4},
                                                     {"type", "VEC2"}});
  s = load_ok(write());
  const std::vector<glm::vec2>& u = s.meshes[0].uvs;
  EXPECT_NEAR(u[4].x, 128.0f / 255.0f, 1e-6f);  // kIndices[4] = 3: (128, 51) / 255
  EXPECT_NEAR(u[4].y, 0.2f, 1e-6f);
  EXPECT_EQ(u[1], glm::vec2(1, 0));  // kIndices[1] = 1
  EXPECT_EQ(u[2], glm::vec2(0, 1));  // kIndices[2] = 2
  EXPECT_EQ(u[3], glm::vec2(0, 0));  // kIndices[3] = 0
  std::printf("  u8 normalised uv of vertex 3: (%.6f %.6f)\n", u[4].x, u[4].y);
  model_["accessors"].back()["count"] = 3;
  EXPECT_NE(load_error(write()).find("TEXCOORD_0 has 3 elements, POSITION has 4"),
            std::string::npos);
  prim()["attributes"].erase("TEXCOORD_0");
  EXPECT_TRUE(load_ok(write()).meshes[0].uvs.empty());
}

TEST(GltfTextures, duck_base_colour_texture_is_the_same_from_file_and_from_glb) {
  core::Scene gltf = load_ok(kModels + "Duck/Duck.gltf");
  core::Scene glb = load_ok(kModels + "Duck/Duck.glb");
  int w = 0, h = 0;
  core::Result<core::Aov> direct = core::read_image_float(kModels + "Duck/DuckCM.png", &w, &h);
  ASSERT_TRUE(direct.ok()) << direct.error().message;
  for (const core::Scene* s : {&gltf, &glb}) {
    ASSERT_EQ(s->textures.size(), 1u);
    const core::Material& mat = s->materials[s->objects[0].material];
    ASSERT_EQ(mat.base_color_texture, 0);
    const core::Texture& t = s->textures[0];
    EXPECT_EQ(t.width, w);
    EXPECT_EQ(t.height, h);
    ASSERT_EQ(t.rgba.size(), static_cast<size_t>(w) * h * 4);
    EXPECT_EQ(s->meshes[0].uvs.size(), s->meshes[0].positions.size());
    // sRGB bytes as stored: OpenImageIO's own float reading, times 255, gives the same bytes.
    int off_by_more_than_one = 0;
    for (size_t i = 0; i < static_cast<size_t>(w) * h; i += 97) {
      for (int c = 0; c < 3; ++c) {
        float expected = direct->data[i * direct->channels + c] * 255.0f;
        off_by_more_than_one += std::abs(t.rgba[i * 4 + c] - expected) > 1.0f;
      }
    }
    EXPECT_EQ(off_by_more_than_one, 0);
  }
  EXPECT_EQ(gltf.textures[0].rgba, glb.textures[0].rgba);
  std::printf("  DuckCM.png: %dx%d, %d channels in the file; first texel %d %d %d %d\n", w, h,
              direct->channels, gltf.textures[0].rgba[0], gltf.textures[0].rgba[1],
              gltf.textures[0].rgba[2], gltf.textures[0].rgba[3]);
}

TEST(GltfTextures, cesium_man_jpeg_in_its_glb_is_decoded_and_its_skin_is_noted) {
  core::Scene s = load_ok(kModels + "CesiumMan/CesiumMan.glb");
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_GT(s.textures[0].width, 0);
  EXPECT_EQ(s.textures[0].rgba.size(),
            static_cast<size_t>(s.textures[0].width) * s.textures[0].height * 4);
  EXPECT_TRUE(has_note(s, "1 skin(s) ignored"));
  EXPECT_TRUE(has_note(s, "1 animation(s) ignored"));
  std::printf("  CesiumMan: texture %dx%d; notes:\n", s.textures[0].width, s.textures[0].height);
  for (const std::string& n : s.notes) std::printf("    %s\n", n.c_str());
}

class SmallGltfTextured : public SmallGltf {
 protected:
  void SetUp() override {
    SmallGltf::SetUp();
    int view = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 1, 1}));
    prim()["attributes"]["TEXCOORD_0"] = add_accessor(
        {{"bufferView", view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    model_["materials"] = Json::parse(R"([
        {"name": "a", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}},
        {"name": "b", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1],
                                               "baseColorTexture": {"index": 0}}}])");
    model_["textures"] = Json::parse(R"([{"source": 0}])");
    Json second = prim();
    second["material"] = 1;
    prim()["material"] = 0;
    model_["meshes"][0]["primitives"].push_back(second);
  }
  void set_image(const Json& image) { model_["images"] = Json::array({image}); }
};

TEST_F(SmallGltfTextured, data_uri_png_is_decoded_once_for_both_materials) {
  set_image({{"uri", "data:image/png;base64," + base64(png_bytes(dir_, 3, 2))}});
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.textures.size(), 1u);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].base_color_texture, 0);
  EXPECT_EQ(s.materials[1].base_color_texture, 0);
  const core::Texture& t = s.textures[0];
  ASSERT_EQ(t.width, 3);
  ASSERT_EQ(t.height, 2);
  const uint8_t texel_2_1[4] = {20, 20, 200, 255};  // x = 2, y = 1 (row 0 is the top)
  for (int c = 0; c < 4; ++c) EXPECT_EQ(t.rgba[(1 * 3 + 2) * 4 + c], texel_2_1[c]);
  EXPECT_EQ(t.name, "image 0");
}

TEST_F(SmallGltfTextured, image_file_in_the_model_folder_and_in_a_buffer_view_are_decoded) {
  std::string png = png_bytes(dir_, 5, 4);
  std::ofstream(dir_ / "wood tex.png", std::ios::binary) << png;
  set_image({{"uri", "wood%20tex.png"}, {"name", "wood"}});
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 5);
  EXPECT_EQ(s.textures[0].name, "image 0 'wood'");
  int view = add_view(png);
  set_image({{"bufferView", view}, {"mimeType", "image/png"}});
  core::Scene from_view = load_ok(write());
  ASSERT_EQ(from_view.textures.size(), 1u);
  EXPECT_EQ(from_view.textures[0].rgba, s.textures[0].rgba);
}

TEST_F(SmallGltfTextured, oversized_missing_and_undecodable_images_are_errors) {
  set_image({{"uri", "data:image/png;base64," + base64(png_bytes(dir_, 4097, 1))}});
  EXPECT_NE(load_error(write()).find("image 0: 4097x1 is over the limit of 4096 a side"),
            std::string::npos);
  set_image({{"uri", "missing.png"}});
  EXPECT_NE(
      load_error(write()).find("image 0: " + (dir_ / "missing.png").string() + ": no such file"),
      std::string::npos);
  set_image({{"uri", "data:image/png;base64," + base64("not an image at all")}});
  EXPECT_NE(load_error(write()).find("image 0: not a PNG or JPEG image"), std::string::npos);
  // A PNG cut short is refused before OpenImageIO reads it (its reader leaks when libpng reads past
  // the end, found by LeakSanitizer in the asan build).
  std::string cut = png_bytes(dir_, 16, 16);
  cut.resize(cut.size() / 2);
  set_image({{"uri", "data:image/png;base64," + base64(cut)}});
  EXPECT_NE(load_error(write()).find("image 0: cannot decode"), std::string::npos);
  // An image no material uses is never decoded.
  model_.erase("materials");
  prim().erase("material");
  model_["meshes"][0]["primitives"][1].erase("material");
  EXPECT_TRUE(load_ok(write()).textures.empty());
}

TEST(TextureDecode, the_budget_refuses_before_decoding_and_shrinks_by_what_was_decoded) {
  const fs::path dir = fs::temp_directory_path();
  std::string png = png_bytes(dir, 16, 16);  // 1024 bytes decoded
  std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(png.data()), png.size());
  uint64_t budget = 1000;
  core::Result<core::Texture> r = core::decode_texture(bytes, "t", core::kMaxTextureSide, &budget);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("over their cap of 256 MiB"), std::string::npos);
  EXPECT_EQ(budget, 1000u);
  budget = 3000;
  r = core::decode_texture(bytes, "t", core::kMaxTextureSide, &budget);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(budget, 3000u - 1024u);
  r = core::decode_texture(bytes, "t", 15, &budget);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "t: 16x16 is over the limit of 15 a side");
}

// A PNG whose header claims 1 x 2^31-1: refused in one line of ours, with nothing from libpng on
// stderr (it prints "Invalid IHDR data" itself when it gets to read such a header).
TEST(TextureDecode, a_png_header_past_the_side_limit_is_refused_before_libpng_sees_it) {
  std::string png = png_bytes(fs::temp_directory_path(), 4, 4);
  const uint32_t tall = 0x7FFFFFFF;
  for (int i = 0; i < 4; ++i) png[20 + i] = static_cast<char>((tall >> (24 - 8 * i)) & 0xFF);
  // The chunk's CRC (PNG's CRC-32 over type and data, bytes 12..28), so only the size is wrong.
  uint32_t crc = 0xFFFFFFFFu;
  for (int i = 12; i < 29; ++i) {
    crc ^= static_cast<uint8_t>(png[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xFFFFFFFFu;
  for (int i = 0; i < 4; ++i) png[29 + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xFF);
  std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(png.data()), png.size());
  uint64_t budget = core::kMaxTextureBytes;
  testing::internal::CaptureStderr();
  const core::Result<core::Texture> r =
      core::decode_texture(bytes, "t", core::kMaxTextureSide, &budget);
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "t: 4x2147483647 is over the limit of 4096 a side");
  EXPECT_EQ(err, "");
}

TEST_F(SmallGltf, directional_light_is_the_sun_and_other_lights_are_noted) {
  model_["extensionsUsed"] = {"KHR_lights_punctual"};
  model_["extensions"] = Json::parse(R"({"KHR_lights_punctual": {"lights": [
      {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 3},
      {"type": "point", "intensity": 40},
      {"type": "directional"}]}})");
  // Rotated -90 degrees about X, the node's -Z (the light's travel) points down: it comes from +Y.
  model_["nodes"].push_back({{"name", "sun"},
                             {"rotation", {-0.70710678, 0, 0, 0.70710678}},
                             {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  model_["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  model_["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  model_["scenes"][0]["nodes"] = {0, 1, 2, 3};
  const std::string path = write();
  core::Scene s = load_ok(path);
  EXPECT_TRUE(s.sun_from_file);
  expect_near3(s.sun.from, {0, 1, 0}, 1e-6f);
  expect_near3(s.sun.color, {1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(s.sun.intensity, 3.0f);  // lux, used as it is
  EXPECT_TRUE(has_note(s, "1 point or spot light(s) ignored"));
  EXPECT_TRUE(has_note(s, "1 more directional light(s) ignored"));
  // load_scene lights a glTF with the default rigs but keeps its own sun.
  core::Result<core::Scene> lit = core::load_scene(path);
  ASSERT_TRUE(lit.ok()) << lit.error().message;
  expect_near3(lit->sun.from, {0, 1, 0}, 1e-6f);
  EXPECT_FLOAT_EQ(lit->sun.intensity, 3.0f);
  model_["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 7;
  EXPECT_NE(load_error(write()).find("node 1 'sun': KHR_lights_punctual light 7 does not exist"),
            std::string::npos);
}

TEST_F(SmallGltf, perspective_cameras_are_placed_by_their_nodes) {
  model_["cameras"] = Json::parse(R"([
      {"type": "perspective", "name": "front", "perspective": {"yfov": 0.6, "znear": 0.05, "zfar": 50}},
      {"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.1}},
      {"type": "orthographic", "name": "top",
       "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}}])");
  // Node 1 under a parent scaled by 3: the camera's directions stay unit length.
  model_["nodes"].push_back({{"name", "rig"}, {"scale", {3, 3, 3}}, {"children", {2}}});
  model_["nodes"].push_back({{"name", "cam_node"}, {"translation", {0, 1, 5}}, {"camera", 0}});
  model_["nodes"].push_back(
      {{"name", "eye"}, {"rotation", {0, 0.70710678, 0, 0.70710678}}, {"camera", 1}});
  model_["nodes"].push_back({{"camera", 2}});
  model_["scenes"][0]["nodes"] = {0, 1, 3, 4};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.cameras.size(), 2u);
  const auto& [front_name, front] = s.cameras[0];
  EXPECT_EQ(front_name, "front");
  expect_near3(front.position, {0, 3, 15});
  expect_near3(front.target, {0, 3, 14});
  expect_near3(front.up, {0, 1, 0});
  EXPECT_NEAR(front.fov_y_deg, 0.6f * 180.0f / 3.14159265f, 1e-4f);
  EXPECT_FLOAT_EQ(front.near, 0.05f);
  EXPECT_FLOAT_EQ(front.far, 50.0f);
  const auto& [eye_name, eye] = s.cameras[1];
  EXPECT_EQ(eye_name, "eye");  // the camera has no name: its node's
  // +90 degrees about Y takes the camera's -Z to -X.
  expect_near3(eye.target - eye.position, {-1, 0, 0}, 1e-6f);
  EXPECT_GT(eye.far, 100.0f * eye.near) << "infinite projection: far from the scene's extent";
  EXPECT_TRUE(has_note(s, "camera 'top' (orthographic) skipped"));
  std::printf("  cameras: %s at (%g %g %g); %s far %g\n", front_name.c_str(), front.position.x,
              front.position.y, front.position.z, eye_name.c_str(), eye.far);
  model_["cameras"][0]["perspective"]["yfov"] = 0;
  s = load_ok(write());
  EXPECT_EQ(s.cameras.size(), 1u);
  EXPECT_TRUE(has_note(s, "camera 'front' skipped: yfov is not in (0, pi)"));
}

TEST_F(SmallGltf, required_extensions_this_loader_cannot_read_are_refused) {
  model_["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  EXPECT_EQ(load_ok(write()).triangle_count(), 2u) << "used but not required: the plain data";
  model_["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_NE(load_error(write()).find(
                "requires extension KHR_draco_mesh_compression, which twinlight does not implement"),
            std::string::npos);
}

}  // namespace

namespace uri_policy_tests {

using namespace gltf_test;

// The buffer moved to `uri` (written at `file`), the model refused or allowed by the policy.
class UriPolicy : public SmallGltf {
 protected:
  std::string use_buffer_file(const fs::path& file, const std::string& uri) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << buffer();
    model_["buffers"][0]["uri"] = uri;
    return write();
  }
  core::LoadOptions allow() const {
    core::LoadOptions o;
    o.allow_outside_files = true;
    return o;
  }
};

TEST_F(UriPolicy, uris_inside_the_model_folder_resolve) {
  const std::string path = use_buffer_file(dir_ / "sub/data bin.bin", "sub/../sub/data%20bin.bin");
  EXPECT_EQ(load_ok(path).triangle_count(), 2u);
}

TEST_F(UriPolicy, absolute_paths_parent_folders_and_file_uris_are_refused_unless_allowed) {
  const fs::path outside = dir_.parent_path() / (dir_.filename().string() + "_outside.bin");
  struct Case {
    std::string uri;
    const char* why;
  };
  const Case cases[] = {
      {outside.string(), "refused: an absolute path is outside the model's folder"},
      {"../" + outside.filename().string(), "refused: '..' leaves the model's folder"},
      {"sub/../../" + outside.filename().string(), "refused: '..' leaves the model's folder"},
      {"file://" + outside.string(), "refused: a file: URI may point anywhere"},
  };
  for (const Case& c : cases) {
    const std::string path = use_buffer_file(outside, c.uri);
    std::string m = load_error(path);
    EXPECT_EQ(m, path + ": buffer 0 uri '" + c.uri + "': " + c.why +
                     " (--allow-outside-files allows it)");
    EXPECT_EQ(load_ok(path, allow()).triangle_count(), 2u) << c.uri;
  }
  fs::remove(outside);
}

TEST_F(UriPolicy, a_symlink_out_of_the_folder_is_refused) {
  const fs::path outside = dir_.parent_path() / (dir_.filename().string() + "_target.bin");
  std::ofstream(outside, std::ios::binary) << buffer();
  fs::create_symlink(outside, dir_ / "link.bin");
  model_["buffers"][0]["uri"] = "link.bin";
  const std::string path = write();
  EXPECT_NE(load_error(path).find("buffer 0 uri 'link.bin': refused: it resolves to " +
                                  outside.string() + ", outside the model's folder"),
            std::string::npos);
  EXPECT_EQ(load_ok(path, allow()).triangle_count(), 2u);
  fs::remove(outside);
}

TEST_F(UriPolicy, image_uris_follow_the_same_policy_and_other_schemes_are_never_fetched) {
  model_["images"] = Json::parse(R"([{"uri": "/etc/passwd"}])");
  EXPECT_NE(load_error(write()).find("image 0 uri '/etc/passwd': refused: an absolute path"),
            std::string::npos);
  model_["images"] = Json::parse(R"([{"uri": "https://example.com/a.png"}])");
  EXPECT_NE(load_error(write(), allow()).find("URI scheme 'https' is not supported"),
            std::string::npos);
  model_["buffers"][0]["uri"] = "bad%zzescape.bin";
  model_.erase("images");
  EXPECT_NE(load_error(write()).find("invalid percent-encoding"), std::string::npos);
}

TEST_F(UriPolicy, buffers_larger_than_declared_or_than_the_cap_are_refused_before_reading) {
  std::ofstream(dir_ / "big.bin", std::ios::binary) << buffer() << "extra";
  model_["buffers"][0]["uri"] = "big.bin";
  EXPECT_NE(load_error(write()).find("big.bin is 97 bytes, larger than its declared byteLength 92"),
            std::string::npos);
  std::ofstream(dir_ / "short.bin", std::ios::binary) << buffer().substr(0, 90);
  model_["buffers"][0]["uri"] = "short.bin";
  EXPECT_NE(load_error(write()).find("short.bin is 90 bytes, smaller than its declared byteLength"),
            std::string::npos);
  // A declared length over the cap is refused from the JSON alone: the file is never opened.
  model_["buffers"][0]["uri"] = "absent.bin";
  model_["buffers"][0]["byteLength"] = 5000000000ull;
  core::LoadOptions small;
  small.memory_cap_bytes = 1 << 20;
  std::string m = load_error(write(), small);
  EXPECT_NE(m.find("buffer 0: 5000000000 bytes would take the model over its memory cap of "
                   "1048576 bytes"),
            std::string::npos);
  // The main file counts too.
  model_["buffers"][0]["byteLength"] = 92;
  model_["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(buffer());
  small.memory_cap_bytes = 100;
  EXPECT_NE(load_error(write(), small).find("over the limit"), std::string::npos);
  // A data URI that holds more or fewer bytes than declared.
  model_["buffers"][0]["byteLength"] = 91;
  EXPECT_NE(load_error(write()).find("its data URI holds 92 bytes, byteLength says 91"),
            std::string::npos);
}

TEST(UriPolicyUnit, resolution_cases) {
  struct Case {
    const char* uri;
    bool allow;
    const char* expected;  // a path, or the start of an error after "!"
  };
  const Case cases[] = {
      {"a.bin", false, "/m/a.bin"},
      {"./x/../a.bin", false, "/m/a.bin"},
      {"a%2Fb.bin", false, "/m/a/b.bin"},
      {"../a.bin", true, "/a.bin"},
      {"file:///tmp/a.bin", true, "/tmp/a.bin"},
      {"file://localhost/tmp/a.bin", true, "/tmp/a.bin"},
      {"file://host/tmp/a.bin", true, "!a file: URI on another host"},
      {"FILE:a.bin", false, "!refused: a file: URI"},
      {"a%00.bin", false, "!contains a NUL"},
      {"", false, "!empty URI"},
      {"C:\\x.bin", false, "!URI scheme 'C' is not supported"},
  };
  for (const Case& c : cases) {
    core::Result<std::string> r = core::resolve_external_uri(c.uri, "/m", c.allow);
    if (c.expected[0] == '!') {
      ASSERT_FALSE(r.ok()) << c.uri;
      EXPECT_EQ(r.error().message.rfind(c.expected + 1, 0), 0u) << r.error().message;
    } else {
      ASSERT_TRUE(r.ok()) << c.uri << ": " << r.error().message;
      EXPECT_EQ(*r, c.expected);
    }
  }
}

}  // namespace uri_policy_tests
