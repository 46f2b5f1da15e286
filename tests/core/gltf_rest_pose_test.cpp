// The glTF loader draws a static file as its author meant it at rest: morph targets under their
// default weights, KHR_texture_transform on the base colour's coordinates, and only the required
// extensions it implements. Vertices or placements beyond the renderer's +-1e9 bound, and URIs
// holding a NUL, are refused with one line naming them.
#include <gtest/gtest.h>

#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "tests/core/gltf_test_support.hpp"

namespace {

using namespace gltf_test;

// Two morph targets over SmallGltf's 4 vertices: target 0 lifts every vertex by +Y, target 1
// moves vertex 3 by +X; each also carries NORMAL and TEXCOORD_0 displacements.
class MorphedGltf : public SmallGltf {
 protected:
  void SetUp() override {
    SmallGltf::SetUp();
    const int normals = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
    prim()["attributes"]["NORMAL"] = vec3_accessor(normals);
    const int uv = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 1, 1}));
    prim()["attributes"]["TEXCOORD_0"] =
        add_accessor({{"bufferView", uv}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    const int lift = add_view(bytes_of<float>({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}));
    const int push = add_view(bytes_of<float>({0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0}));
    const int bend = add_view(bytes_of<float>({1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}));
    const int shift = add_view(bytes_of<float>({0.5f, 0, 0.5f, 0, 0.5f, 0, 0.5f, 0}));
    prim()["targets"] = Json::array(
        {{{"POSITION", vec3_accessor(lift)}, {"NORMAL", vec3_accessor(bend)},
          {"TEXCOORD_0", add_accessor({{"bufferView", shift}, {"componentType", 5126},
                                       {"count", 4}, {"type", "VEC2"}})}},
         {{"POSITION", vec3_accessor(push)}}});
    model_["nodes"][0].erase("translation");
    model_["nodes"][0].erase("scale");
  }
  int vec3_accessor(int view) {
    return add_accessor(
        {{"bufferView", view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  }
  static glm::vec3 rest(const core::Mesh& m, size_t vertex) {
    for (size_t i = 0; i < m.indices.size(); ++i) {
      if (kIndices[i] == vertex) return m.positions[m.indices[i]];
    }
    return glm::vec3(NAN);
  }
};

TEST_F(MorphedGltf, the_rest_pose_is_the_weighted_sum_of_the_targets) {
  core::Scene none = load_ok(write());
  for (uint32_t v = 0; v < 4; ++v) EXPECT_EQ(rest(none.meshes[0], v), kP[v]) << "no weights: base";

  model_["meshes"][0]["weights"] = {0.5, 2.0};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const core::Mesh& m = s.meshes[0];
  for (uint32_t v = 0; v < 4; ++v) {
    const glm::vec3 want = kP[v] + 0.5f * glm::vec3(0, 1, 0) + (v == 3 ? 2.0f : 0.0f) * glm::vec3(1, 0, 0);
    expect_near3(rest(m, v), want);
  }
  // NORMAL: (0,0,1) + 0.5 (1,0,0), renormalised; TEXCOORD_0 moved by 0.5 (0.5, 0).
  expect_near3(m.normals[0], glm::normalize(glm::vec3(0.5f, 0, 1)));
  expect_unit_normals(m);
  EXPECT_NEAR(m.uvs[0].x, 0.25f, 1e-6f);
  EXPECT_NEAR(m.uvs[0].y, 0.0f, 1e-6f);
  EXPECT_EQ(m.bounds.max.y, 1.5f) << "bounds of the posed mesh";
}

TEST_F(MorphedGltf, a_nodes_weights_override_the_meshes_and_each_pose_is_its_own_mesh) {
  model_["meshes"][0]["weights"] = {1.0, 0.0};
  Json other = model_["nodes"][0];
  other["name"] = "pushed";
  other["weights"] = {0.0, 1.0};
  model_["nodes"].push_back(other);
  Json same = model_["nodes"][0];
  same["name"] = "same";
  model_["nodes"].push_back(same);
  model_["scenes"][0]["nodes"] = {0, 1, 2};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.meshes.size(), 2u) << "two poses; the third node shares the first's";
  EXPECT_EQ(s.objects[0].mesh, s.objects[2].mesh);
  expect_near3(rest(s.meshes[s.objects[0].mesh], 0), kP[0] + glm::vec3(0, 1, 0));
  expect_near3(rest(s.meshes[s.objects[1].mesh], 3), kP[3] + glm::vec3(1, 0, 0));
  expect_near3(rest(s.meshes[s.objects[1].mesh], 0), kP[0]);
}

TEST_F(MorphedGltf, weights_that_do_not_match_the_targets_are_errors) {
  model_["meshes"][0]["weights"] = {1.0};
  EXPECT_NE(load_error(write()).find("mesh 0: 1 morph weights for a primitive of 2 morph targets"),
            std::string::npos);
  model_["meshes"][0]["weights"] = {1.0, 1e30};
  EXPECT_NE(load_error(write()).find("weights: a weight is beyond +-1e9"), std::string::npos);
  model_["meshes"][0]["weights"] = {1.0, 0.0};
  model_["accessors"][prim()["targets"][0]["POSITION"].get<int>()]["count"] = 3;
  EXPECT_NE(load_error(write()).find("morph target 0: POSITION has 3 elements, the primitive has 4"),
            std::string::npos);
}

class TransformedGltf : public SmallGltf {
 protected:
  void SetUp() override {
    SmallGltf::SetUp();
    const int uv = add_view(bytes_of<float>({0, 0, 1, 0, 0, 1, 1, 1}));
    prim()["attributes"]["TEXCOORD_0"] =
        add_accessor({{"bufferView", uv}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    // A 1x1 white PNG in a data URI; the texture's content is not what is tested.
    const fs::path png = dir_ / "white.png";
    const std::vector<uint8_t> white = {255, 255, 255, 255};
    EXPECT_TRUE(core::write_png_rgba8(png.string(), 1, 1, white).ok());
    model_["images"] = {{{"uri", "data:image/png;base64," + base64(read_bytes(png.string()))}}};
    model_["textures"] = {{{"source", 0}}};
    model_["materials"] = Json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
        "extensions": {"KHR_texture_transform": {}}}}}])");
    prim()["material"] = 0;
  }
  Json& transform() {
    return model_["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]
                 ["KHR_texture_transform"];
  }
  // The transformed uv of SmallGltf's vertex `v` (uvs (0,0), (1,0), (0,1), (1,1)).
  static glm::vec2 uv_of(const core::Scene& s, uint32_t v) {
    const core::Mesh& m = s.meshes[s.objects[0].mesh];
    for (size_t i = 0; i < m.indices.size(); ++i) {
      if (kIndices[i] == v) return m.uvs[m.indices[i]];
    }
    return glm::vec2(NAN);
  }
};

TEST_F(TransformedGltf, offset_rotation_and_scale_map_the_coordinates_as_the_extension_says) {
  model_["extensionsUsed"] = {"KHR_texture_transform"};
  model_["extensionsRequired"] = {"KHR_texture_transform"};
  transform() = {{"offset", {0.5, 0.25}}};
  core::Scene s = load_ok(write());
  EXPECT_EQ(uv_of(s, 1), glm::vec2(1.5f, 0.25f));
  transform() = {{"scale", {2.0, -1.0}}};
  s = load_ok(write());
  EXPECT_EQ(uv_of(s, 2), glm::vec2(0.0f, -1.0f));
  // Rotation by +90 degrees: the ratified extension's R takes (1, 0) to (cos, sin) = (0, 1).
  transform() = {{"rotation", 1.5707963267948966}};
  s = load_ok(write());
  const glm::vec2 r = uv_of(s, 1);
  EXPECT_NEAR(r.x, 0.0f, 1e-6f);
  EXPECT_NEAR(r.y, 1.0f, 1e-6f);
  // T R S together, the extension's own example: the lower-left quadrant, turned 90 degrees.
  transform() = {{"offset", {0.0, 1.0}}, {"rotation", 1.5707963267948966}, {"scale", {0.5, 0.5}}};
  s = load_ok(write());
  const glm::vec2 all = uv_of(s, 3);  // (1, 1) -> S (0.5, 0.5) -> R (-0.5, 0.5) -> T (-0.5, 1.5)
  EXPECT_NEAR(all.x, -0.5f, 1e-6f);
  EXPECT_NEAR(all.y, 1.5f, 1e-6f);
  EXPECT_EQ(s.meshes.size(), 1u) << "transformed where it is converted, not copied";
}

TEST_F(TransformedGltf, a_transform_only_changes_the_primitives_of_its_material) {
  Json plain = prim();
  plain["material"] = 1;
  model_["meshes"][0]["primitives"].push_back(plain);
  model_["materials"].push_back(Json::parse(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})"));
  transform() = {{"offset", {0.5, 0.0}}};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(uv_of(s, 1), glm::vec2(1.5f, 0.0f));
  const core::Mesh& second = s.meshes[s.objects[1].mesh];
  EXPECT_EQ(second.uvs[second.indices[1]], glm::vec2(1.0f, 0.0f)) << "material 1 has no transform";
}

TEST_F(TransformedGltf, malformed_transforms_and_a_texcoord_override_are_reported) {
  transform() = {{"offset", {0.5}}};
  EXPECT_NE(load_error(write()).find("KHR_texture_transform offset is not an array of 2 numbers"),
            std::string::npos);
  transform() = {{"rotation", "a lot"}};
  EXPECT_NE(load_error(write()).find("KHR_texture_transform rotation is not a number"),
            std::string::npos);
  transform() = {{"scale", {1e30, 1.0}}};
  EXPECT_NE(load_error(write()).find("scale[0] is not a finite number within +-1e9"),
            std::string::npos);
  transform() = {{"texCoord", 1}};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("TEXCOORD_1; only TEXCOORD_0 is read"), std::string::npos);
}

TEST_F(SmallGltf, required_extensions_are_refused_unless_implemented) {
  for (const char* implemented : {"KHR_mesh_quantization", "KHR_lights_punctual",
                                  "KHR_texture_transform"}) {
    model_["extensionsUsed"] = {implemented};
    model_["extensionsRequired"] = {implemented};
    EXPECT_EQ(load_ok(write()).triangle_count(), 2u) << implemented;
  }
  for (const char* other : {"KHR_texture_basisu", "KHR_materials_unlit",
                            "KHR_materials_pbrSpecularGlossiness", "EXT_meshopt_compression"}) {
    model_["extensionsUsed"] = {other};
    model_.erase("extensionsRequired");
    EXPECT_EQ(load_ok(write()).triangle_count(), 2u) << other << " used only: ignored";
    model_["extensionsRequired"] = {other};
    EXPECT_NE(load_error(write()).find(std::string("requires extension ") + other +
                                       ", which twinlight does not implement"),
              std::string::npos);
  }
}

TEST_F(SmallGltf, vertices_and_placements_beyond_the_coordinate_bound_are_refused) {
  // 1.5e38 is a finite float, valid accessor data; it would make the camera infinite.
  int view = add_view(bytes_of<float>({0, 0, 0, 1.5e38f, 0, 0, 0, 1, 0, 0, 0, 1}));
  prim()["attributes"]["POSITION"] =
      add_accessor({{"bufferView", view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  EXPECT_NE(load_error(write()).find("POSITION element 1 has a coordinate of"), std::string::npos);
  prim()["attributes"]["POSITION"] = 0;
  model_["nodes"][0]["translation"] = {1e30, 0, 0};
  EXPECT_NE(load_error(write()).find("node 0 'corner' places its mesh at a coordinate of"),
            std::string::npos);
  model_["nodes"][0]["translation"] = {0, 0, 0};
  model_["nodes"][0]["scale"] = {1e20, 1e20, 1e20};
  EXPECT_NE(load_error(write()).find("beyond the renderer's bound of +-1e9"), std::string::npos);
  model_["nodes"][0]["scale"] = {1e8, 1e8, 1e8};
  EXPECT_EQ(load_ok(write()).objects.size(), 1u) << "1e8 is inside the bound";
}

TEST_F(SmallGltf, a_uri_holding_a_nul_is_refused_and_says_so) {
  std::ofstream(dir_ / "a.bin", std::ios::binary) << buffer();
  for (const std::string& uri : {std::string("a.bin\0.png", 10), std::string("a.bin%00.png")}) {
    model_["buffers"][0]["uri"] = uri;
    const std::string e = load_error(write());
    EXPECT_EQ(e.find('\0'), std::string::npos) << "a NUL in the message would cut it short";
    EXPECT_NE(e.find("NUL"), std::string::npos) << e;
  }
}

// A model's own units set the size-dependent settings it leaves unset: the same box in
// millimetres, metres and kilometres gets the same radius and shadow reach relative to its size.
TEST_F(SmallGltf, unset_radius_and_shadow_reach_follow_the_models_size) {
  for (double scale : {0.001, 1.0, 10000.0}) {
    model_["nodes"][0]["scale"] = {scale, scale, scale};
    model_["nodes"][0]["translation"] = {0, 0, 0};
    const std::string path = write();
    core::Result<core::Scene> s = core::load_scene(path);
    ASSERT_TRUE(s.ok()) << s.error().message;
    const core::Bounds b = core::scene_bounds(*s);
    const float diagonal = glm::length(b.max - b.min);
    EXPECT_NEAR(diagonal, std::sqrt(3.0) * scale, 1e-5 * scale);
    EXPECT_NEAR(s->settings.ssao_radius, core::kSsaoRadiusPerDiagonal * diagonal, 1e-6 * diagonal);
    EXPECT_NEAR(s->settings.shadow_max_distance, core::kShadowReachPerDiagonal * diagonal,
                1e-5 * diagonal);
    EXPECT_TRUE(s->settings.ssao_radius_from_size);
    EXPECT_TRUE(s->settings.shadow_max_distance_from_size);
  }
  // The proportions are builtin:default's own: fitted to its bounds, it keeps 0.5 m and 80 m.
  core::Scene room = core::load_scene("builtin:default").value();
  EXPECT_FALSE(room.settings.ssao_radius_from_size) << "a builtin scene keeps its own";
  core::fit_settings_to_scene_size(room, core::scene_bounds(room), true, true);
  EXPECT_NEAR(room.settings.ssao_radius, 0.5f, 1e-5f);
  EXPECT_NEAR(room.settings.shadow_max_distance, 80.0f, 1e-3f);
}

}  // namespace

namespace {

using namespace gltf_test;

// Finite floats whose products leave float range: a base colour, a sun, a camera beyond the bound.
TEST_F(SmallGltf, colours_lights_and_cameras_that_would_overflow_are_refused_or_skipped) {
  model_["materials"] = Json::parse(R"([{"pbrMetallicRoughness": {"baseColorFactor": [3e38, 1, 1, 1]}}])");
  prim()["material"] = 0;
  EXPECT_NE(load_error(write()).find("material 0 baseColorFactor 3e+38 is outside [0, 1]"),
            std::string::npos);
  model_.erase("materials");
  prim().erase("material");

  model_["extensionsUsed"] = {"KHR_lights_punctual"};
  model_["extensions"] = Json::parse(
      R"({"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 3e38}]}})");
  model_["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  model_["scenes"][0]["nodes"] = {0, 1};
  EXPECT_NE(load_error(write()).find("intensity is not a number in [0, 1e9]"), std::string::npos);
  model_["extensions"]["KHR_lights_punctual"]["lights"][0] = {
      {"type", "directional"}, {"color", {3e38, 1, 1}}};
  EXPECT_NE(load_error(write()).find("color is beyond +-1e9"), std::string::npos);
  model_["nodes"].erase(1);
  model_.erase("extensions");
  model_["scenes"][0]["nodes"] = {0};

  model_["cameras"] = Json::parse(
      R"([{"type": "perspective", "name": "far", "perspective": {"yfov": 0.6, "znear": 0.1}}])");
  model_["nodes"].push_back({{"camera", 0}, {"translation", {1e30, 0, 0}}});
  model_["scenes"][0]["nodes"] = {0, 1};
  core::Scene s = load_ok(write());
  EXPECT_TRUE(s.cameras.empty());
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0], "camera 'far' skipped: its node places it beyond the renderer's bound of +-1e9");
}

}  // namespace
