// Tests of the glTF loader (core/scene_io/gltf_loader.hpp) and of load_scene / frame_bounds / scene_bounds
// (core/scene_io/scene_loader.hpp): real models checked against numbers read from their own JSON, small
// glTFs written here, and broken files that must give one-line errors and never crash.
#include "core/scene_io/gltf_loader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "core/scene_io/scene_loader.hpp"
#include "gltf_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace gltf_test;

TEST(GltfLoader, box_gltf_matches_its_accessors_node_matrix_and_material) {
  std::string path = kModels + "Box/Box.gltf";
  Json j = gltf_json(path);
  const Json& prim = j["meshes"][0]["primitives"][0];
  const Json& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  size_t index_count = j["accessors"][prim["indices"].get<int>()]["count"];
  core::Scene s = load_ok(path);
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.triangle_count(), index_count / 3);
  std::printf("  Box.gltf: %zu triangles\n", s.triangle_count());
  const core::Mesh& mesh = s.meshes[0];
  EXPECT_EQ(mesh.positions.size(), pos["count"].get<size_t>());
  expect_near3(mesh.bounds.min, vec3_of(pos["min"]));
  expect_near3(mesh.bounds.max, vec3_of(pos["max"]));
  expect_unit_normals(mesh);
  // Node 0 carries a matrix (a translation of z = 2 in this copy); node 1, its child, the mesh.
  std::vector<float> m = j["nodes"][0]["matrix"].get<std::vector<float>>();
  EXPECT_EQ(s.objects[0].world, glm::make_mat4(m.data()));
  EXPECT_EQ(s.objects[0].name, j["meshes"][0]["name"].get<std::string>());  // the node has none
  core::Bounds b = core::scene_bounds(s);
  glm::vec3 t(m[12], m[13], m[14]);
  expect_near3(b.min, vec3_of(pos["min"]) + t);
  expect_near3(b.max, vec3_of(pos["max"]) + t);
  std::vector<float> color = j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"];
  ASSERT_EQ(s.materials.size(), 1u);
  expect_near3(s.materials[s.objects[0].material].base_color, {color[0], color[1], color[2]});
}

TEST(GltfLoader, box_glb_applies_its_node_rotation) {
  std::string path = kModels + "Box/Box.glb";
  Json j = gltf_json(path);
  std::vector<float> m = j["nodes"][0]["matrix"].get<std::vector<float>>();
  core::Scene s = load_ok(path);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.triangle_count(), 12u);
  EXPECT_EQ(s.objects[0].world, glm::make_mat4(m.data()));
  // The matrix takes y to -z: the mesh's +y face normal points along -z in the world.
  EXPECT_EQ(glm::vec3(s.objects[0].world * glm::vec4(0, 1, 0, 0)), glm::vec3(0, 0, -1));
}

TEST(GltfLoader, duck_gltf_and_glb_match_their_accessors) {
  for (const char* name : {"Duck/Duck.gltf", "Duck/Duck.glb"}) {
    std::string path = kModels + name;
    Json j = gltf_json(path);
    const Json& prim = j["meshes"][0]["primitives"][0];
    const Json& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
    size_t index_count = j["accessors"][prim["indices"].get<int>()]["count"];
    float scale = j["nodes"][0]["matrix"][0];  // a uniform 0.01 on the root
    core::Scene s = load_ok(path);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.triangle_count(), index_count / 3);
    EXPECT_EQ(s.triangle_count(), 4212u);
    EXPECT_EQ(s.meshes[0].positions.size(), pos["count"].get<size_t>());
    expect_near3(s.meshes[0].bounds.min, vec3_of(pos["min"]));
    expect_near3(s.meshes[0].bounds.max, vec3_of(pos["max"]));
    core::Bounds b = core::scene_bounds(s);
    expect_near3(b.min, scale * vec3_of(pos["min"]));
    expect_near3(b.max, scale * vec3_of(pos["max"]));
    expect_unit_normals(s.meshes[0]);
    // The material has no baseColorFactor: glTF's default is white.
    expect_near3(s.materials[s.objects[0].material].base_color, glm::vec3(1.0f));
    std::printf("  %s: %zu triangles, world bounds (%g %g %g)..(%g %g %g)\n", name,
                s.triangle_count(), b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z);
  }
}

TEST(GltfLoader, fox_non_indexed_without_normals_gets_flat_normals) {
  std::string path = kModels + "Fox/Fox.gltf";
  Json j = gltf_json(path);
  const Json& prim = j["meshes"][0]["primitives"][0];
  ASSERT_FALSE(prim.contains("indices"));
  ASSERT_FALSE(prim["attributes"].contains("NORMAL"));
  const Json& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  core::Scene s = load_ok(path);
  ASSERT_EQ(s.meshes.size(), 1u);
  const core::Mesh& mesh = s.meshes[0];
  EXPECT_EQ(s.triangle_count(), pos["count"].get<size_t>() / 3);
  std::printf("  Fox.gltf: %zu triangles\n", s.triangle_count());
  expect_near3(mesh.bounds.min, vec3_of(pos["min"]), 1e-4f);
  expect_near3(mesh.bounds.max, vec3_of(pos["max"]), 1e-4f);
  expect_unit_normals(mesh);
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3* p = &mesh.positions[mesh.indices[t]];
    const glm::vec3& n = mesh.normals[mesh.indices[t]];
    EXPECT_EQ(n, mesh.normals[mesh.indices[t + 1]]);
    EXPECT_EQ(n, mesh.normals[mesh.indices[t + 2]]);
    EXPECT_NEAR(glm::dot(n, p[1] - p[0]), 0.0f, 1e-3f * glm::length(p[1] - p[0]));
    EXPECT_NEAR(glm::dot(n, p[2] - p[0]), 0.0f, 1e-3f * glm::length(p[2] - p[0]));
  }
}

TEST(GltfLoader, cornell_box_objects_are_named_after_nodes_with_triangles_from_accessors) {
  std::string path = kModels + "CornellBox/cornell_box_spheres.glb";
  Json j = gltf_json(path);
  size_t expected_triangles = 0;
  std::vector<std::string> names;
  for (const Json& node : j["nodes"]) {
    if (!node.contains("mesh")) continue;
    names.push_back(node["name"]);
    for (const Json& p : j["meshes"][node["mesh"].get<int>()]["primitives"]) {
      expected_triangles += j["accessors"][p["indices"].get<int>()]["count"].get<size_t>() / 3;
    }
  }
  core::Scene s = load_ok(path);
  EXPECT_EQ(s.triangle_count(), expected_triangles);
  EXPECT_EQ(s.triangle_count(), 1936u);  // as MANIFEST.txt says
  ASSERT_EQ(s.objects.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.objects[i].name, names[i]);
  EXPECT_GE(s.find_object("Floor"), 0);
}

TEST_F(SmallGltf, u8_indices_without_normals_give_flat_face_normals) {
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.meshes.size(), 1u);
  const core::Mesh& mesh = s.meshes[0];
  EXPECT_EQ(mesh.name, "two_triangles");
  // Un-indexed: 6 vertices, in index order, with indices 0..5.
  ASSERT_EQ(mesh.positions.size(), 6u);
  for (uint32_t i = 0; i < 6; ++i) {
    EXPECT_EQ(mesh.indices[i], i);
    EXPECT_EQ(mesh.positions[i], kP[kIndices[i]]);
  }
  // (1,0,0) x (0,1,0) = +z for the first triangle; (0,0,1) x (1,0,0) = +y for the second.
  for (int i = 0; i < 3; ++i) EXPECT_EQ(mesh.normals[i], glm::vec3(0, 0, 1));
  for (int i = 3; i < 6; ++i) EXPECT_EQ(mesh.normals[i], glm::vec3(0, 1, 0));
  EXPECT_EQ(mesh.bounds.min, glm::vec3(0));
  EXPECT_EQ(mesh.bounds.max, glm::vec3(1));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "corner");
  EXPECT_EQ(glm::vec3(s.objects[0].world * glm::vec4(1, 1, 1, 1)), glm::vec3(3, 4, 5));
  core::Bounds b = core::scene_bounds(s);
  EXPECT_EQ(b.min, glm::vec3(1, 2, 3));
  EXPECT_EQ(b.max, glm::vec3(3, 4, 5));
  // No material on the primitive: the default 0.8 grey.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[s.objects[0].material].base_color, glm::vec3(0.8f));
}

TEST_F(SmallGltf, indices_of_every_width_and_none_give_the_same_triangles) {
  std::vector<std::vector<glm::vec3>> corners;
  for (int accessor : {1, 2, 3}) {
    prim()["indices"] = accessor;
    core::Scene s = load_ok(write());
    ASSERT_EQ(s.meshes.size(), 1u);
    corners.push_back(s.meshes[0].positions);
  }
  EXPECT_EQ(corners[0], corners[1]);
  EXPECT_EQ(corners[0], corners[2]);
  // Without indices the 4 positions are read in order; 4 is not a whole number of triangles.
  prim().erase("indices");
  EXPECT_NE(load_error(write()).find("4 indices do not make whole triangles"), std::string::npos);
}

TEST_F(SmallGltf, given_normals_are_kept_indexed_and_normalised) {
  // The positions read again as normals: (0,0,0) has no direction, so use positions 1..3 only.
  model_["accessors"].push_back({{"bufferView", 0},
                                 {"byteOffset", 12},
                                 {"componentType", 5126},
                                 {"count", 3},
                                 {"type", "VEC3"}});
  model_["accessors"][0]["byteOffset"] = 12;
  model_["accessors"][0]["count"] = 3;
  prim()["attributes"]["NORMAL"] = 4;
  prim().erase("indices");
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions.size(), 3u);
  EXPECT_EQ(s.meshes[0].normals[0], glm::vec3(1, 0, 0));
  EXPECT_EQ(s.meshes[0].normals[2], glm::vec3(0, 0, 1));
  // POSITION element 0 is (0,0,0): as a normal it has no direction.
  model_["accessors"][4]["byteOffset"] = 0;
  EXPECT_NE(load_error(write()).find("NORMAL element 0 has zero length"), std::string::npos);
}

TEST_F(SmallGltf, non_triangle_primitives_are_skipped_without_error) {
  Json lines = prim();
  lines["mode"] = 1;
  Json points = prim();
  points["mode"] = 0;
  Json explicit_triangles = prim();
  explicit_triangles["mode"] = 4;
  model_["meshes"][0]["primitives"] = {lines, prim(), points, explicit_triangles};
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].name, "two_triangles#1");
  EXPECT_EQ(s.meshes[1].name, "two_triangles#3");
}

TEST_F(SmallGltf, node_transforms_multiply_down_the_hierarchy) {
  model_["nodes"] = Json::parse(R"([
    {"name": "root", "translation": [10, 0, 0], "children": [1]},
    {"name": "spin", "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476], "children": [2]},
    {"name": "leaf", "mesh": 0, "matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]}])");
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "leaf");
  // Scale 2, then +90 degrees about y takes +x to -z, then translate by 10 along x.
  expect_near3(glm::vec3(s.objects[0].world * glm::vec4(1, 0, 0, 1)), {10, 0, -2});
  expect_near3(glm::vec3(s.objects[0].world * glm::vec4(0, 0, 1, 1)), {12, 0, 0});
}

TEST_F(SmallGltf, default_scene_then_scene_zero_then_all_roots_are_drawn) {
  model_["nodes"] = Json::parse(R"([{"name": "a", "mesh": 0}, {"name": "b", "mesh": 0}])");
  model_["scenes"] = Json::parse(R"([{"nodes": [0]}, {"nodes": [1]}])");
  model_["scene"] = 1;
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "b");
  EXPECT_EQ(s.meshes.size(), 1u);
  model_.erase("scene");
  s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].name, "a");
  model_.erase("scenes");
  s = load_ok(write());
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.meshes.size(), 1u) << "two nodes share one converted mesh";
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
}

TEST_F(SmallGltf, material_base_colour_is_read) {
  model_["materials"] = Json::parse(R"([{"name": "paint",
      "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 0.5]}}])");
  prim()["material"] = 0;
  core::Scene s = load_ok(write());
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "paint");
  expect_near3(s.materials[0].base_color, {0.2f, 0.4f, 0.6f});
  prim()["material"] = 3;
  EXPECT_NE(load_error(write()).find("mesh 0 primitive 0: material 3 does not exist (1 defined)"),
            std::string::npos);
}

TEST_F(SmallGltf, external_bin_buffer_is_read_from_the_gltf_folder) {
  std::ofstream(dir_ / "small.bin", std::ios::binary) << buffer();
  model_["buffers"][0]["uri"] = "small.bin";
  EXPECT_EQ(load_ok(write()).triangle_count(), 2u);
  fs::remove(dir_ / "small.bin");
  EXPECT_NE(load_error(write()).find("small.bin"), std::string::npos);
}

TEST_F(SmallGltf, index_out_of_range_is_an_error) {
  model_["accessors"][0]["count"] = 3;  // index 3 is used
  EXPECT_NE(
      load_error(write()).find("mesh 0 primitive 0: index 4 is 3, out of range for 3 vertices"),
      std::string::npos);
}

TEST_F(SmallGltf, accessor_that_overruns_its_buffer_view_is_an_error) {
  model_["accessors"][0]["count"] = 5;  // 60 bytes in a 48-byte view
  EXPECT_NE(load_error(write()).find("5 elements from offset 0 overrun bufferView 0 of 48 bytes"),
            std::string::npos);
  model_["accessors"][0]["count"] = 4;
  model_["accessors"][0]["byteOffset"] = 4;
  EXPECT_NE(load_error(write()).find("overrun bufferView 0"), std::string::npos);
  model_["accessors"][0]["byteOffset"] = 0;
  model_["bufferViews"][0]["byteStride"] = 16;  // 3 * 16 + 12 = 60 > 48
  EXPECT_NE(load_error(write()).find("overrun bufferView 0"), std::string::npos);
}

TEST_F(SmallGltf, buffer_view_that_overruns_its_buffer_is_an_error) {
  model_["bufferViews"][3]["byteLength"] = 28;  // ends at 96 in a 92-byte buffer
  prim()["indices"] = 3;
  EXPECT_NE(load_error(write()).find("bufferView 3 (offset 68, length 28) overruns buffer 0 of 92"),
            std::string::npos);
}

TEST_F(SmallGltf, stride_smaller_than_an_element_is_an_error) {
  model_["bufferViews"][0]["byteStride"] = 8;
  EXPECT_NE(load_error(write()).find("byteStride 8 is less than its element size 12"),
            std::string::npos);
}

TEST_F(SmallGltf, wrong_accessor_type_or_component_type_is_an_error) {
  prim()["indices"] = 0;  // a VEC3 FLOAT accessor as indices
  EXPECT_NE(load_error(write()).find("indices (accessor 0) is VEC3, expected SCALAR"),
            std::string::npos);
  prim()["indices"] = 1;
  prim()["attributes"]["POSITION"] = 1;  // u8 SCALAR as positions
  EXPECT_NE(load_error(write()).find("POSITION (accessor 1) is SCALAR, expected VEC3"),
            std::string::npos);
  model_["accessors"][0]["componentType"] = 5123;  // u16 VEC3 positions
  prim()["attributes"]["POSITION"] = 0;
  EXPECT_NE(load_error(write()).find("POSITION (accessor 0) has unsupported component type 5123"),
            std::string::npos);
}

TEST_F(SmallGltf, normal_count_unlike_position_count_is_an_error) {
  model_["accessors"].push_back(
      {{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  prim()["attributes"]["NORMAL"] = 4;
  EXPECT_NE(load_error(write()).find("NORMAL has 3 elements, POSITION has 4"), std::string::npos);
}

TEST_F(SmallGltf, glb_suffix_without_glb_magic_is_an_error) {
  EXPECT_NE(load_error(write("text.glb")).find("not a binary glTF"), std::string::npos);
}

TEST(GltfLoaderMalformed, index_out_of_range_files_are_errors) {
  for (const char* name : {"IndexOutOfRange.gltf", "AllIndicesOutOfRange.gltf"}) {
    std::string m = load_error(kMalformed + "assimp/IndexOutOfRange/" + name);
    EXPECT_NE(m.find("out of range for 24 vertices"), std::string::npos);
  }
  EXPECT_NE(load_error(kMalformed + "tinygltf/models/BoundsChecking/invalid-primitive-indices.gltf")
                .find("indices accessor out of bounds"),
            std::string::npos);
}

TEST(GltfLoaderMalformed, recursive_nodes_are_errors) {
  EXPECT_NE(load_error(kMalformed + "assimp/RecursiveNodes/RecursiveNodes.gltf").find("cycle"),
            std::string::npos);
  EXPECT_NE(load_error(kMalformed + "gltf-validator/node/node_loop.gltf").find("cycle"),
            std::string::npos);
  EXPECT_NE(load_error(kMalformed + "gltf-validator/node/node_parent_override.gltf")
                .find("node 2 is a child of both node 0 and node 1"),
            std::string::npos);
  EXPECT_NE(load_error(kMalformed + "gltf-validator/scene/non_root_node.gltf")
                .find("lists node 1 as a root, but it is a child of node 0"),
            std::string::npos);
}

TEST(GltfLoaderMalformed, missing_bin_is_an_error) {
  EXPECT_NE(load_error(kMalformed + "assimp/MissingBin/BoxTextured.gltf").find("BoxTextured0.bin"),
            std::string::npos);
  EXPECT_NE(load_error(kMalformed + "gltf-validator/buffer/not_found.gltf").find("not_found.bin"),
            std::string::npos);
}

TEST(GltfLoaderMalformed, bad_references_and_values_are_errors) {
  struct Case {
    const char* file;
    const char* expected;
  };
  const Case cases[] = {
      {"assimp/TestNoRootNode/NoScene.gltf", "default scene 0 does not exist (0 defined)"},
      {"gltf-validator/node/unresolved_mesh.gltf", "node 0: mesh 0 does not exist"},
      {"gltf-validator/node/unresolved_child_node.gltf", "node 0: child node 1 does not exist"},
      {"assimp/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
       "POSITION element 0 is not finite"},
      {"assimp/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", "NORMAL element 0 has zero length"},
      {"assimp/IncorrectVertexArrays/Cube.gltf",
       "bufferView 2 (offset 504, length 432) overruns buffer 0 of 514 bytes"},
      {"gltf-validator/node/infinite_transform.gltf", "number overflow"},
      {"gltf-validator/glb/invalid_magic.glb", "not a binary glTF"},
  };
  for (const Case& c : cases) {
    EXPECT_NE(load_error(kMalformed + c.file).find(c.expected), std::string::npos) << c.file;
  }
}

TEST(GltfLoaderMalformed, every_malformed_asset_loads_or_fails_with_one_line_and_no_crash) {
  int loaded = 0, refused = 0;
  for (const auto& e : fs::recursive_directory_iterator(kMalformed)) {
    std::string ext = e.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    std::string path = e.path().string();
    core::Result<core::Scene> r = core::load_gltf(path);
    if (r.ok()) {
      ++loaded;
      for (const core::Object& o : r->objects) {
        ASSERT_LT(static_cast<size_t>(o.mesh), r->meshes.size()) << path;
        ASSERT_LT(static_cast<size_t>(o.material), r->materials.size()) << path;
      }
      for (const core::Mesh& m : r->meshes) {
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size()) << path;
      }
      continue;
    }
    ++refused;
    EXPECT_EQ(r.error().message.rfind(path + ": ", 0), 0u) << r.error().message;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
    EXPECT_GT(r.error().message.size(), path.size() + 2) << "says what is wrong";
  }
  std::printf("  malformed assets: %d loaded (nothing wrong that matters here), %d refused\n",
              loaded, refused);
  EXPECT_GT(refused, 50);
}

TEST(SceneLoader, load_scene_picks_the_loader_by_prefix_and_suffix) {
  core::Result<core::Scene> gltf = core::load_scene(kModels + "Box/Box.gltf");
  ASSERT_TRUE(gltf.ok()) << gltf.error().message;
  EXPECT_EQ(gltf->triangle_count(), 12u);
  core::Result<core::Scene> glb = core::load_scene(kModels + "Duck/Duck.glb");
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  EXPECT_EQ(glb->triangle_count(), 4212u);
  core::Result<core::Scene> builtin = core::load_scene("builtin:default");
  ASSERT_TRUE(builtin.ok()) << builtin.error().message;
  EXPECT_GT(builtin->triangle_count(), 0u);
  core::Result<core::Scene> json = core::load_scene("/no/such/dir/room.scene.json");
  ASSERT_FALSE(json.ok());
  EXPECT_EQ(json.error().message, "/no/such/dir/room.scene.json: no such file");
  core::Result<core::Scene> obj = core::load_scene("models/teapot.obj");
  ASSERT_FALSE(obj.ok());
  EXPECT_EQ(obj.error().message.rfind("models/teapot.obj: ", 0), 0u);
  for (const char* kind : {"builtin:NAME", ".json", ".gltf", ".glb"}) {
    EXPECT_NE(obj.error().message.find(kind), std::string::npos) << kind;
  }
}

TEST(SceneLoader, frame_bounds_keeps_the_bounding_sphere_inside_fov_and_depth_range) {
  const core::Bounds boxes[] = {{{-1, -1, -1}, {1, 1, 1}},
                                {{10, 0, -5}, {12, 0.5f, 40}},
                                {{0, 0, 0}, {0.001f, 0.002f, 0.001f}},
                                {{-500, -2, -500}, {500, 30, 500}}};
  for (const core::Bounds& b : boxes) {
    for (float fov : {20.0f, 60.0f, 120.0f}) {
      core::Camera cam = core::frame_bounds(b, fov);
      glm::vec3 c = b.center();
      float r = 0.5f * glm::length(b.max - b.min);
      glm::vec3 forward = glm::normalize(cam.target - cam.position);
      float dist = glm::length(cam.target - cam.position);
      EXPECT_EQ(cam.target, c);
      expect_near3(-forward, glm::normalize(glm::vec3(0.6f, 0.45f, 1.0f)));
      EXPECT_NEAR(dist * std::sin(glm::radians(fov / 2)), 1.1f * r, 1e-4f * dist);  // 10% margin
      EXPECT_FLOAT_EQ(cam.fov_y_deg, fov);
      EXPECT_GT(cam.near, 0.0f);
      EXPECT_LT(cam.near, dist - r);  // the sphere's nearest point
      EXPECT_GT(cam.far, dist + r);   // and its farthest
      EXPECT_LT(cam.far / cam.near, 100.0f);
    }
  }
  core::Camera cam = core::frame_bounds({{-1, -1, -1}, {1, 1, 1}});
  std::printf("  unit box at 60 deg: position (%g %g %g), near %g, far %g\n", cam.position.x,
              cam.position.y, cam.position.z, cam.near, cam.far);
}

TEST(SceneLoader, gltf_camera_frames_the_scene_bounds) {
  core::Scene s = load_ok(kModels + "Duck/Duck.gltf");
  core::Camera expected = core::frame_bounds(core::scene_bounds(s));
  EXPECT_EQ(s.camera.position, expected.position);
  EXPECT_EQ(s.camera.target, expected.target);
  EXPECT_FLOAT_EQ(s.camera.near, expected.near);
  EXPECT_FLOAT_EQ(s.camera.far, expected.far);
}

TEST(SceneLoader, scene_bounds_of_a_scene_without_objects_is_empty_at_origin) {
  core::Scene s = load_ok(kMalformed + "assimp/TestNoRootNode/SceneWithoutNodes.gltf");
  EXPECT_TRUE(s.objects.empty());
  core::Bounds b = core::scene_bounds(s);
  EXPECT_EQ(b.min, glm::vec3(0));
  EXPECT_EQ(b.max, glm::vec3(0));
  EXPECT_GT(s.camera.far, s.camera.near);
}

}  // namespace

namespace {

using namespace gltf_test;

// A FIFO named as a buffer's URI inside the model's folder: refused at once, not waited on (an
// open for reading would block until some writer came).
TEST_F(SmallGltf, a_fifo_as_a_buffer_uri_is_refused_without_waiting) {
  const fs::path fifo = dir_ / "small.bin";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  model_["buffers"][0]["uri"] = "small.bin";
  const std::string path = write();
  auto pending = std::async(std::launch::async, [&] { return core::load_gltf(path); });
  if (pending.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    // Release the blocked reader so the test can end, then fail.
    const int fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) close(fd);
    pending.wait();
    FAIL() << "loading waited on the FIFO for 10 s";
  }
  const core::Result<core::Scene> r = pending.get();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("small.bin is not a regular file"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
}

// Strips and fans are valid glTF: drawn as the triangle lists glTF defines (3.7.2.1). The model
// has no normals, so the loader unwelds each triangle for flat normals: the corners are compared
// by position.
TEST_F(SmallGltf, strips_and_fans_become_triangle_lists_with_gltf_winding) {
  prim()["indices"] = 3;  // u32: 0 1 2 0 3 1
  auto corners = [&](int mode) {
    prim()["mode"] = mode;
    core::Scene s = load_ok(write());
    std::vector<glm::vec3> out;
    if (s.meshes.size() != 1u) return out;
    for (uint32_t i : s.meshes[0].indices) out.push_back(s.meshes[0].positions[i]);
    return out;
  };
  auto expect_corners = [&](const std::vector<glm::vec3>& got, const std::vector<int>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) expect_near3(got[i], kP[want[i]]);
  };
  expect_corners(corners(5), {0, 1, 2, 1, 0, 2, 2, 0, 3, 0, 1, 3});  // TRIANGLE_STRIP
  expect_corners(corners(6), {1, 2, 0, 2, 0, 0, 0, 3, 0, 3, 1, 0});  // TRIANGLE_FAN
}

TEST_F(SmallGltf, points_and_lines_are_skipped_with_a_note) {
  prim()["mode"] = 1;  // LINES
  core::Scene s = load_ok(write());
  EXPECT_EQ(s.meshes.size(), 0u);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("mesh 0 primitive 0 skipped: mode 1 (points or lines) is not drawn"),
            std::string::npos)
      << s.notes[0];
}

// A mirrored node (negative determinant) flips the winding (glTF 3.7.4): in world space every
// triangle's winding must still agree with its normal, or back-face culling draws it inside out.
TEST_F(SmallGltf, a_mirrored_node_keeps_its_front_faces_outward) {
  for (float sx : {2.0f, -2.0f}) {
    model_["nodes"][0]["scale"] = {sx, 2, 2};
    core::Scene s = load_ok(write());
    ASSERT_EQ(s.objects.size(), 1u);
    const core::Object& o = s.objects[0];
    const core::Mesh& m = s.meshes[o.mesh];
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(o.world)));
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::vec3 a = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t]], 1.0f));
      const glm::vec3 b = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t + 1]], 1.0f));
      const glm::vec3 c = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t + 2]], 1.0f));
      const glm::vec3 n = normal_matrix * m.normals[m.indices[t]];
      EXPECT_GT(glm::dot(glm::cross(b - a, c - a), n), 0.0f) << "scale x " << sx << ", triangle " << t / 3;
    }
  }
}

}  // namespace
