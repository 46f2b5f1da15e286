// Tests of the scene-file reader (core/scene_io/scene_file.hpp): every supported key read with its values,
// and every class of bad input an error naming the file and the key path.
#include "core/scene_io/scene_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace fs = std::filesystem;

namespace {

const std::string kFile = "test.scene.json";
const std::string kBox = TWINLIGHT_ASSETS "/models/Box/Box.gltf";

core::Result<core::Scene> parse(const std::string& text) {
  return core::parse_scene_json(text, kFile, "");
}

// `body` goes after the gltf key of a file that loads the Box model.
std::string box_scene(const std::string& body) {
  return "{\"gltf\": \"" + kBox + "\"" + (body.empty() ? "" : ", " + body) + "}";
}

// The error message of parsing `text`, which must fail.
std::string error_of(const std::string& text) {
  core::Result<core::Scene> r = parse(text);
  EXPECT_FALSE(r.ok()) << "expected an error for: " << text;
  if (r.ok()) return "";
  std::printf("  error: %s\n", r.error().message.c_str());
  EXPECT_EQ(r.error().kind, core::ErrorKind::kBadInput);
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "an error is one line";
  return r.error().message;
}

void expect_vec3(const glm::vec3& v, float x, float y, float z) {
  EXPECT_FLOAT_EQ(v.x, x);
  EXPECT_FLOAT_EQ(v.y, y);
  EXPECT_FLOAT_EQ(v.z, z);
}

// A fresh directory under the system temp folder, removed at the end of the test.
class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("twinlight_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

using SceneFileOnDisk = TempDir;

TEST(SceneFile, every_supported_key_is_read_with_its_values) {
  core::Result<core::Scene> r = parse(box_scene(R"(
    "camera": {"position": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 1, 0],
               "fov_y_deg": 45, "near": 0.25, "far": 80},
    "sun": {"from": [0, 3, 4], "color": [1, 0.95, 0.9], "intensity": 3.5},
    "rigs": {
      "light": {"axes": {"+x": [0.1, 0.2, 0.3], "-x": [0.4, 0.5, 0.6], "+y": [0.7, 0.8, 0.9],
                         "-y": [-0.1, -0.2, -0.3], "+z": [1, 2, 3], "-z": [4, 5, 6]},
                "lights": [{"from": [2, 0, 0], "color": [1, 0.5, 0.25], "intensity": -0.2},
                           {"from": [0, 0, -1]}]},
      "dark": {"sh9_radiance": [[1, 2, 3], [4, 5, 6], [7, 8, 9], [-1, -2, -3], [0, 0, 0],
                                [0.5, 0.5, 0.5], [1e-3, 2e-3, 3e-3], [10, 20, 30], [0, 1, 0]]}
    },
    "settings": {"exposure": 1.5})"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const core::Scene& s = *r;
  EXPECT_EQ(s.source, kFile);
  EXPECT_EQ(s.triangle_count(), 12u);
  expect_vec3(s.camera.position, 1, 2, 3);
  expect_vec3(s.camera.target, 0, 0.5f, 0);
  expect_vec3(s.camera.up, 0, 1, 0);
  EXPECT_FLOAT_EQ(s.camera.fov_y_deg, 45.0f);
  EXPECT_FLOAT_EQ(s.camera.near, 0.25f);
  EXPECT_FLOAT_EQ(s.camera.far, 80.0f);
  expect_vec3(s.sun.from, 0, 0.6f, 0.8f);  // normalised on load
  expect_vec3(s.sun.color, 1, 0.95f, 0.9f);
  EXPECT_FLOAT_EQ(s.sun.intensity, 3.5f);
  using R = core::RigDesc;
  expect_vec3(s.light_rig.axes[R::kPosX], 0.1f, 0.2f, 0.3f);
  expect_vec3(s.light_rig.axes[R::kNegX], 0.4f, 0.5f, 0.6f);
  expect_vec3(s.light_rig.axes[R::kPosY], 0.7f, 0.8f, 0.9f);
  expect_vec3(s.light_rig.axes[R::kNegY], -0.1f, -0.2f, -0.3f);
  expect_vec3(s.light_rig.axes[R::kPosZ], 1, 2, 3);
  expect_vec3(s.light_rig.axes[R::kNegZ], 4, 5, 6);
  ASSERT_EQ(s.light_rig.lights.size(), 2u);
  expect_vec3(s.light_rig.lights[0].from, 1, 0, 0);
  expect_vec3(s.light_rig.lights[0].color, 1, 0.5f, 0.25f);
  EXPECT_FLOAT_EQ(s.light_rig.lights[0].intensity, -0.2f);
  expect_vec3(s.light_rig.lights[1].from, 0, 0, -1);
  expect_vec3(s.light_rig.lights[1].color, 1, 1, 1);  // DirectionalLight's defaults
  EXPECT_FLOAT_EQ(s.light_rig.lights[1].intensity, 1.0f);
  EXPECT_FALSE(s.light_rig.sh9_radiance.has_value());
  ASSERT_TRUE(s.dark_rig.sh9_radiance.has_value());
  const auto& sh = *s.dark_rig.sh9_radiance;
  expect_vec3(sh[0], 1, 2, 3);
  expect_vec3(sh[3], -1, -2, -3);
  expect_vec3(sh[6], 1e-3f, 2e-3f, 3e-3f);
  expect_vec3(sh[8], 0, 1, 0);
  EXPECT_TRUE(s.dark_rig.lights.empty());
  for (const glm::vec3& a : s.dark_rig.axes) expect_vec3(a, 0, 0, 0);
  EXPECT_FLOAT_EQ(s.settings.exposure, 1.5f);
}

TEST(SceneFile, keys_not_given_keep_the_loaded_scene_values) {
  core::Result<core::Scene> plain = parse(box_scene(""));
  core::Result<core::Scene> r = parse(box_scene(R"("camera": {"fov_y_deg": 30})"));
  ASSERT_TRUE(plain.ok() && r.ok());
  const core::Camera& framed = plain->camera;  // the glTF loader's frame_bounds camera
  expect_vec3(r->camera.position, framed.position.x, framed.position.y, framed.position.z);
  EXPECT_FLOAT_EQ(r->camera.near, framed.near);
  EXPECT_FLOAT_EQ(r->camera.fov_y_deg, 30.0f);
  // A glTF brings no lights: it is lit as builtin:default is (core::apply_default_lighting).
  const core::Scene lit = core::make_builtin_scene("default").value();
  expect_vec3(r->sun.from, lit.sun.from.x, lit.sun.from.y, lit.sun.from.z);
  EXPECT_FLOAT_EQ(r->settings.exposure, lit.settings.exposure);
  EXPECT_EQ(r->light_rig.axes, lit.light_rig.axes);
}

TEST(SceneFile, rig_in_file_replaces_the_loaded_rig_entirely) {
  core::Result<core::Scene> base = parse(R"({"gltf": "builtin:default"})");
  ASSERT_TRUE(base.ok()) << base.error().message;
  bool base_has_axes = false;
  for (const glm::vec3& a : base->light_rig.axes) base_has_axes |= glm::length(a) > 0.0f;
  ASSERT_TRUE(base_has_axes) << "builtin:default should have a light rig with axis lights";
  core::Result<core::Scene> r = parse(R"({"gltf": "builtin:default",
      "rigs": {"light": {"lights": [{"from": [0, 1, 0], "intensity": 0.5}]}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (const glm::vec3& a : r->light_rig.axes) expect_vec3(a, 0, 0, 0);
  ASSERT_EQ(r->light_rig.lights.size(), 1u);
  EXPECT_FLOAT_EQ(r->light_rig.lights[0].intensity, 0.5f);
  // The dark rig was not in the file, so it is the builtin's.
  EXPECT_EQ(r->dark_rig.axes, base->dark_rig.axes);
}

TEST_F(SceneFileOnDisk, relative_gltf_path_is_taken_from_the_scene_folder) {
  fs::create_directories(dir_ / "models");
  fs::copy_file(kBox, dir_ / "models/Box.gltf");
  fs::copy_file(TWINLIGHT_ASSETS "/models/Box/Box0.bin", dir_ / "models/Box0.bin");
  std::string path = write("room.scene.json", R"({"gltf": "models/Box.gltf"})");
  core::Result<core::Scene> r = core::load_scene_file(path);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->source, path);
  EXPECT_EQ(r->triangle_count(), 12u);
}

TEST(SceneFile, unknown_key_names_key_and_file) {
  std::string m = error_of(box_scene(R"("colour": [1, 1, 1])"));
  EXPECT_NE(m.find(kFile + ": colour: unknown key"), std::string::npos);
  m = error_of(box_scene(R"("camera": {"fov": 60})"));
  EXPECT_NE(m.find(kFile + ": camera.fov: unknown key"), std::string::npos);
  m = error_of(box_scene(R"("settings": {"gamma": 2.2})"));
  EXPECT_NE(m.find(kFile + ": settings.gamma: unknown key"), std::string::npos);
}

TEST(SceneFile, unknown_axis_key_names_the_full_key_path) {
  std::string m = error_of(box_scene(R"("rigs": {"light": {"axes": {"+q": [1, 1, 1]}}})"));
  EXPECT_NE(m.find(kFile + ": rigs.light.axes.+q: unknown key"), std::string::npos);
  EXPECT_NE(m.find("+x, -x, +y, -y, +z, -z"), std::string::npos) << "lists the known keys";
  m = error_of(box_scene(R"("rigs": {"light": {"lights": [{}, {"colour": [1, 1, 1]}]}})"));
  EXPECT_NE(m.find(kFile + ": rigs.light.lights[1].colour: unknown key"), std::string::npos);
  m = error_of(box_scene(R"("rigs": {"medium": {}})"));
  EXPECT_NE(m.find(kFile + ": rigs.medium: unknown key"), std::string::npos);
}

TEST(SceneFile, wrong_type_names_key_path_and_types) {
  std::string m = error_of(box_scene(R"("camera": {"fov_y_deg": "60"})"));
  EXPECT_NE(m.find(kFile + ": camera.fov_y_deg: expected a number, got string"), std::string::npos);
  m = error_of(box_scene(R"("sun": {"intensity": true})"));
  EXPECT_NE(m.find(kFile + ": sun.intensity: expected a number, got boolean"), std::string::npos);
  m = error_of(box_scene(R"("rigs": {"dark": {"axes": [1, 2, 3]}})"));
  EXPECT_NE(m.find(kFile + ": rigs.dark.axes: expected an object, got array"), std::string::npos);
  m = error_of(box_scene(R"("rigs": {"light": {"lights": {"from": [0, 1, 0]}}})"));
  EXPECT_NE(m.find(kFile + ": rigs.light.lights: expected an array"), std::string::npos);
  m = error_of(R"({"gltf": 3})");
  EXPECT_NE(m.find(kFile + ": gltf: expected a string, got number"), std::string::npos);
  m = error_of("[1, 2]");
  EXPECT_NE(m.find(kFile + ": expected an object, got array"), std::string::npos);
}

TEST(SceneFile, wrong_array_length_names_key_path) {
  std::string m = error_of(box_scene(R"("camera": {"position": [0, 1]})"));
  EXPECT_NE(m.find(kFile + ": camera.position: expected an array of 3 numbers, got 2"),
            std::string::npos);
  m = error_of(box_scene(R"("rigs": {"light": {"axes": {"-y": [1, 2, 3, 4]}}})"));
  EXPECT_NE(m.find(kFile + ": rigs.light.axes.-y: expected an array of 3 numbers, got 4"),
            std::string::npos);
  m = error_of(box_scene(R"("sun": {"color": [1, "x", 1]})"));
  EXPECT_NE(m.find(kFile + ": sun.color[1]: expected a number, got string"), std::string::npos);
}

TEST(SceneFile, sh9_radiance_needs_exactly_nine_rgb_triples) {
  std::string eight = "[[1,1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1]]";
  std::string m = error_of(box_scene(R"("rigs": {"dark": {"sh9_radiance": )" + eight + "}}"));
  EXPECT_NE(m.find(kFile + ": rigs.dark.sh9_radiance: expected an array of 9 RGB triples, got 8"),
            std::string::npos);
  std::string bad = "[[1,1,1],[1,1,1],[1,1,1],[1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1],[1,1,1]]";
  m = error_of(box_scene(R"("rigs": {"dark": {"sh9_radiance": )" + bad + "}}"));
  EXPECT_NE(m.find(kFile + ": rigs.dark.sh9_radiance[3]: expected an array of 3 numbers, got 2"),
            std::string::npos);
}

TEST(SceneFile, overflowing_and_out_of_float_range_numbers_are_rejected) {
  // nlohmann 3.11 refuses 1e999 itself (error 406); the reader names the key it was under.
  std::string m = error_of(box_scene(R"("sun": {"intensity": 1e999})"));
  EXPECT_NE(m.find(kFile + ": sun.intensity: "), std::string::npos);
  EXPECT_NE(m.find("overflow"), std::string::npos);
  m = error_of(box_scene(R"("camera": {"position": [0, -1e999, 0]})"));
  EXPECT_NE(m.find(kFile + ": camera.position[1]: "), std::string::npos);
  // Finite as a double, infinite as a float.
  m = error_of(box_scene(R"("sun": {"intensity": 1e39})"));
  EXPECT_NE(m.find(kFile + ": sun.intensity: number 1e+39 is out of range for a 32-bit float"),
            std::string::npos);
}

TEST(SceneFile, zero_length_direction_is_rejected) {
  std::string m = error_of(box_scene(R"("sun": {"from": [0, 0, 0]})"));
  EXPECT_NE(m.find(kFile + ": sun.from: direction has zero length"), std::string::npos);
  m = error_of(box_scene(R"("rigs": {"light": {"lights": [{"from": [0, 0, 0]}]}})"));
  EXPECT_NE(m.find(kFile + ": rigs.light.lights[0].from: direction has zero length"),
            std::string::npos);
}

// Every number of a scene file is bounded by 1e9: the overflow cases named by the key, not by the
// maths they would break (a huge direction once read as "zero length", a far camera blamed `up`).
TEST(SceneFile, numbers_beyond_the_format_bound_are_refused_by_key) {
  struct Case {
    const char* body;
    const char* expected;
  };
  const Case cases[] = {
      {R"("sun": {"from": [3e38, 3e38, 0]})", "sun.from[0]: number 3e+38 is beyond"},
      {R"("sun": {"intensity": 2e9})", "sun.intensity: number 2e+09 is beyond"},
      {R"("rigs": {"light": {"lights": [{"from": [0, 1, 0], "color": [1, 1, 1], "intensity": 3e38}]}})",
       "rigs.light.lights[0].intensity: number 3e+38 is beyond"},
      {R"("transform": {"translate": [1e30, 0, 0]})", "transform.translate[0]: number 1e+30 is beyond"},
      {R"("camera": {"position": [3e38, 0, 0]})", "camera.position[0]: number 3e+38 is beyond"},
  };
  for (const Case& c : cases) {
    const std::string m = error_of(box_scene(c.body));
    EXPECT_NE(m.find(kFile + ": " + c.expected + " the scene file's bound of +-1e+09"),
              std::string::npos)
        << c.body << " -> " << m;
  }
  // 1e9 itself is inside.
  EXPECT_TRUE(parse(box_scene(R"("sun": {"intensity": 1e9})")).ok());
}

TEST(SceneFile, camera_out_of_range_values_are_rejected) {
  struct Case {
    const char* camera;
    const char* expected;
  };
  const Case cases[] = {
      {R"({"near": 0})", "camera.near: must be > 0, got 0"},
      {R"({"near": -1})", "camera.near: must be > 0, got -1"},
      {R"({"fov_y_deg": 0})", "camera.fov_y_deg: must be in (0, 180), got 0"},
      {R"({"fov_y_deg": 180})", "camera.fov_y_deg: must be in (0, 180), got 180"},
      {R"({"fov_y_deg": -5})", "camera.fov_y_deg: must be in (0, 180), got -5"},
      {R"({"near": 1, "far": 1})", "camera.far: far (1) must be greater than near (1)"},
      {R"({"near": 5000})", "camera.near: far ("},
      {R"({"near": 0.0001, "far": 10000})",
       "camera.far: far / near is 1e+08, over 1e+07: the projection has no depth precision left"},
      {R"({"position": [1, 1, 1], "target": [1, 1, 1]})",
       "camera.target: equals the camera position"},
      {R"({"position": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]})",
       "camera.up: is zero or parallel to the view direction"},
  };
  for (const Case& c : cases) {
    std::string m = error_of(box_scene(std::string(R"("camera": )") + c.camera));
    EXPECT_NE(m.find(kFile + ": " + c.expected), std::string::npos) << c.camera << " -> " << m;
  }
}

TEST(SceneFile, negative_sun_colour_or_intensity_and_non_positive_exposure_are_rejected) {
  std::string m = error_of(box_scene(R"("sun": {"color": [1, -0.5, 1]})"));
  EXPECT_NE(m.find(kFile + ": sun.color[1]: must be >= 0, got -0.5"), std::string::npos);
  m = error_of(box_scene(R"("sun": {"intensity": -1})"));
  EXPECT_NE(m.find(kFile + ": sun.intensity: must be >= 0, got -1"), std::string::npos);
  m = error_of(box_scene(R"("settings": {"exposure": 0})"));
  EXPECT_NE(m.find(kFile + ": settings.exposure: must be > 0, got 0"), std::string::npos);
}

TEST(SceneFile, shadow_cookie_marks_the_named_objects_and_pancake_is_read) {
  core::Result<core::Scene> r = parse(
      R"({"gltf": "builtin:default", "shadow_cookie": ["Wall_North", "Room"],
          "settings": {"shadows": {"pancake": "vertex"}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  int cookies = 0;
  for (const core::Object& o : r->objects) {
    cookies += o.shadow_cookie;
    EXPECT_EQ(o.shadow_cookie, o.name == "Wall_North" || o.name == "Room") << o.name;
  }
  EXPECT_EQ(cookies, 2);
  EXPECT_EQ(r->settings.shadow_pancake, core::Pancake::kVertex);
  r = parse(R"({"gltf": "builtin:default", "settings": {"shadows": {"max_distance": 150}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FLOAT_EQ(r->settings.shadow_max_distance, 150.0f);
  EXPECT_EQ(
      error_of(R"({"gltf": "builtin:default", "settings": {"shadows": {"max_distance": -1}}})"),
      kFile + ": settings.shadows.max_distance: must be > 0, got -1");
  r = parse(R"({"gltf": "builtin:default", "settings": {"shadows": {"pancake": "depth_clamp"}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->settings.shadow_pancake, core::Pancake::kDepthClamp);
  for (const core::Object& o : r->objects) EXPECT_FALSE(o.shadow_cookie) << o.name;
  EXPECT_EQ(
      error_of(R"({"gltf": "builtin:default", "settings": {"shadows": {"pancake": "near"}}})"),
      kFile + ": settings.shadows.pancake: expected \"depth_clamp\" or \"vertex\", got \"near\"");
  EXPECT_EQ(error_of(R"({"gltf": "builtin:default", "settings": {"shadows": {"pancake": 1}}})"),
            kFile + ": settings.shadows.pancake: expected a string, got number");
}

TEST(SceneFile, shadow_settings_are_read_into_the_scene) {
  core::Result<core::Scene> r = parse(
      R"({"gltf": "builtin:default", "settings": {"shadows": {"cascades": 2, "resolution": 1024}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::printf("settings.shadows: %d cascades of %d\n", r->settings.shadow_cascades,
              r->settings.shadow_resolution);
  EXPECT_EQ(r->settings.shadow_cascades, 2);
  EXPECT_EQ(r->settings.shadow_resolution, 1024);
}

TEST(SceneFile, ssao_radius_is_read_into_the_settings) {
  core::Result<core::Scene> r =
      parse(R"({"gltf": "builtin:default", "settings": {"ssao": {"radius": 0.35}}})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FLOAT_EQ(r->settings.ssao_radius, 0.35f);
}

TEST(SceneFile, volumes_are_read_with_their_values_and_defaults) {
  core::Result<core::Scene> r = parse(box_scene(R"("volumes": [
      {"shape": "box", "center": [2, 1, 0], "size": [4, 2, 4], "rotation_deg": [0, 30, 0],
       "falloff_start": 0.5, "scale_bias": 1.25},
      {"center": [-1, 0.5, 3]}])"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->volumes.size(), 2u);
  const core::Volume& box = r->volumes[0];
  EXPECT_EQ(box.shape, core::Volume::Shape::kBox);
  expect_vec3(box.center, 2, 1, 0);
  expect_vec3(box.size, 4, 2, 4);
  expect_vec3(box.rotation_deg, 0, 30, 0);
  EXPECT_FLOAT_EQ(box.falloff_start, 0.5f);
  EXPECT_FLOAT_EQ(box.scale_bias, 1.25f);
  const core::Volume defaults;
  const core::Volume& sphere = r->volumes[1];
  EXPECT_EQ(sphere.shape, core::Volume::Shape::kSphere);
  expect_vec3(sphere.center, -1, 0.5f, 3);
  expect_vec3(sphere.size, defaults.size.x, defaults.size.y, defaults.size.z);
  expect_vec3(sphere.rotation_deg, 0, 0, 0);
  EXPECT_FLOAT_EQ(sphere.falloff_start, defaults.falloff_start);
  EXPECT_FLOAT_EQ(sphere.scale_bias, defaults.scale_bias);
  std::printf("  box volume size (%g %g %g), sphere default scale_bias %g\n", box.size.x,
              box.size.y, box.size.z, sphere.scale_bias);
}

TEST(SceneFile, volumes_in_the_file_replace_the_loaded_scene_volumes) {
  core::Result<core::Scene> base = parse(R"({"gltf": "builtin:default"})");
  ASSERT_TRUE(base.ok()) << base.error().message;
  ASSERT_EQ(base->volumes.size(), 1u) << "builtin:default has its indoor volume";
  core::Result<core::Scene> none = parse(R"({"gltf": "builtin:default", "volumes": []})");
  ASSERT_TRUE(none.ok()) << none.error().message;
  EXPECT_TRUE(none->volumes.empty());
  core::Result<core::Scene> two = parse(
      R"({"gltf": "builtin:default", "volumes": [{"size": [2, 2, 2]}, {"shape": "sphere"}]})");
  ASSERT_TRUE(two.ok()) << two.error().message;
  EXPECT_EQ(two->volumes.size(), 2u);
}

TEST(SceneFile, bad_volumes_name_the_key_path_and_problem) {
  struct Case {
    const char* body;
    const char* expected;
  };
  const Case cases[] = {
      {R"("volumes": {"shape": "box"})", "volumes: expected an array of volumes, got object"},
      {R"("volumes": [3])", "volumes[0]: expected an object, got number"},
      {R"("volumes": [{"shape": "cone"}])",
       "volumes[0].shape: unknown shape 'cone' (expected sphere or box)"},
      {R"("volumes": [{"shape": 1}])", "volumes[0].shape: expected a string, got number"},
      {R"("volumes": [{}, {"radius": 2}])",
       "volumes[1].radius: unknown key (expected one of: "
       "shape, center, size, rotation_deg, falloff_start, "
       "scale_bias)"},
      {R"("volumes": [{"size": [1, 0, 1]}])", "volumes[0].size[1]: must be > 0, got 0"},
      {R"("volumes": [{"size": [1, 1, -2]}])", "volumes[0].size[2]: must be > 0, got -2"},
      {R"("volumes": [{"size": [1, 1]}])",
       "volumes[0].size: expected an array of 3 numbers, got 2 elements"},
      {R"("volumes": [{"center": [0, "1", 0]}])",
       "volumes[0].center[1]: expected a number, got string"},
      {R"("volumes": [{"center": [0, 1e39, 0]}])",
       "volumes[0].center[1]: number 1e+39 is out of range for a 32-bit float"},
      {R"("volumes": [{"rotation_deg": [0, 1e400, 0]}])", "volumes[0].rotation_deg[1]:"},
      {R"("volumes": [{"falloff_start": 1}])",
       "volumes[0].falloff_start: must be in [0, 1), got 1"},
      {R"("volumes": [{"falloff_start": -0.1}])",
       "volumes[0].falloff_start: must be in [0, 1), got -0.1"},
      {R"("volumes": [{"scale_bias": 0.99}])", "volumes[0].scale_bias: must be >= 1, got 0.99"},
      {R"("volumes": [{"scale_bias": true}])",
       "volumes[0].scale_bias: expected a number, got boolean"},
      {R"("volumes": [{"shape": "box", "shape": "sphere"}])", "volumes[0].shape: duplicate key"},
  };
  for (const Case& c : cases) {
    std::string m = error_of(box_scene(c.body));
    EXPECT_EQ(m.rfind(kFile + ": " + c.expected, 0), 0u) << m;
  }
}

TEST(SceneFile, not_yet_supported_keys_are_type_checked_first) {
  const std::string d = R"({"gltf": "builtin:default", )";
  struct Case {
    std::string body;
    const char* expected;
  };
  const Case cases[] = {
      {R"("drop_shadow": []})", "drop_shadow: expected an object, got array"},
      {R"("drop_shadow": {"width": 1}})", "drop_shadow.node: required key is missing"},
      {R"("drop_shadow": {"node": 7}})", "drop_shadow.node: expected a string, got number"},
      {R"("drop_shadow": {"node": "Hero", "width": 0}})", "drop_shadow.width: must be > 0, got 0"},
      {R"("drop_shadow": {"node": "Hero", "height": -1}})",
       "drop_shadow.height: must be > 0, got -1"},
      {R"("drop_shadow": {"node": "Hero", "depth": 1}})",
       "drop_shadow.depth: unknown key (expected one of: node, width, height)"},
      {R"("shadow_cookie": "Wall_North"})",
       "shadow_cookie: expected an array of node names, got string"},
      {R"("shadow_cookie": ["Wall_North", 2]})", "shadow_cookie[1]: expected a string, got number"},
      {R"("shadow_cookie": [""]})", "shadow_cookie[0]: must not be empty"},
      {R"("settings": {"ssao": {"radius": -0.5}}})", "settings.ssao.radius: must be > 0, got -0.5"},
      {R"("settings": {"ssao": {"radius": 0.5, "taps": 6}}})",
       "settings.ssao.taps: unknown key (expected one of: radius, method)"},
      {R"("settings": {"ssao": {"method": "hbao"}}})",
       "settings.ssao.method: 'hbao' is not vo, vo_plain, points, horizon or off"},
      {R"("settings": {"ssao": {"method": 1}}})", "settings.ssao.method: expected a string, got number"},
      {R"("settings": {"ssao": 1}})", "settings.ssao: expected an object, got number"},
      {R"("settings": {"shadows": {"cascades": 2.5}}})",
       "settings.shadows.cascades: expected an integer, got number"},
      {R"("settings": {"shadows": {"cascades": 0}}})",
       "settings.shadows.cascades: must be in [1, 8], got 0"},
      {R"("settings": {"shadows": {"resolution": 99999999999999999999}}})",
       "settings.shadows.resolution:"},
      {R"("settings": {"shadows": {"resolution": 18446744073709551615}}})",
       "settings.shadows.resolution: must be in [16, 8192], got 18446744073709551615"},
      {R"("settings": {"shadow": {}}})",
       "settings.shadow: unknown key (expected one of: exposure, ssao, shadows)"},
  };
  for (const Case& c : cases) {
    std::string m = error_of(d + c.body);
    EXPECT_EQ(m.rfind(kFile + ": " + c.expected, 0), 0u) << m;
  }
}

TEST(SceneFile, drop_shadow_and_cookie_names_must_be_nodes_of_the_loaded_scene) {
  std::string m = error_of(R"({"gltf": "builtin:default", "drop_shadow": {"node": "Villain"}})");
  EXPECT_EQ(m, kFile + ": drop_shadow.node: no node named 'Villain' in builtin:default");
  m = error_of(R"({"gltf": "builtin:default", "shadow_cookie": ["Wall_North", "Wall_South"]})");
  EXPECT_EQ(m, kFile + ": shadow_cookie[1]: no node named 'Wall_South' in builtin:default");
  // A glTF's nodes: Box.gltf has one named node with a mesh, "Mesh" being the mesh's name.
  m = error_of(box_scene(R"("shadow_cookie": ["Hero"])"));
  EXPECT_EQ(m, kFile + ": shadow_cookie[0]: no node named 'Hero' in " +
                   fs::path(kBox).lexically_normal().string());
}

// Found by tests/fuzz/scene_file_fuzz.cpp: a key with an escaped newline made a two-line error.
TEST(SceneFile, key_with_a_newline_still_gives_a_one_line_error) {
  std::string m = error_of("{\n  \"a\\n\": [2.1, 1.17, 4.6]0.1[]\xc4\n}\n");
  EXPECT_EQ(m.rfind(kFile + ": a ", 0), 0u) << m;
  m = error_of(box_scene(R"("rigs": {"li\nght": {}})"));
  EXPECT_EQ(m.rfind(kFile + ": rigs.li ght: unknown key", 0), 0u) << m;
}

TEST(SceneFile, missing_gltf_key_is_an_error) {
  std::string m = error_of(R"({"sun": {"intensity": 1}})");
  EXPECT_EQ(m, kFile + ": gltf: required key is missing");
}

TEST(SceneFile, syntax_error_reports_nlohmann_byte_position_and_key_path) {
  std::string text = box_scene(R"("camera": {"near": tru})");
  size_t bad = text.find("tru}");
  std::string m = error_of(text);
  EXPECT_NE(m.find(kFile + ": camera.near: invalid JSON at byte "), std::string::npos);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(m, match, std::regex("at byte ([0-9]+)")));
  size_t byte = std::stoul(match[1]);
  std::printf("  'tru}' starts at byte %zu, error reported at byte %zu\n", bad, byte);
  EXPECT_GE(byte, bad);
  EXPECT_LE(byte, bad + 4);
  EXPECT_NE(m.find("syntax error"), std::string::npos);
  m = error_of(box_scene(R"("sun": {"intensity": 1,})"));
  EXPECT_NE(m.find("invalid JSON at byte"), std::string::npos);
  m = error_of("");
  EXPECT_NE(m.find(kFile + ": invalid JSON at byte"), std::string::npos);
}

TEST(SceneFile, duplicate_key_is_rejected) {
  std::string m = error_of(box_scene(R"("sun": {"intensity": 1, "intensity": 2})"));
  EXPECT_EQ(m, kFile + ": sun.intensity: duplicate key");
}

TEST(SceneFile, bad_gltf_reference_names_scene_file_and_gltf) {
  std::string m = error_of(R"({"gltf": "/no/such/room.gltf"})");
  EXPECT_EQ(m, kFile + ": gltf: /no/such/room.gltf: no such file");
  m = error_of(R"({"gltf": "builtin:no_such_scene"})");
  EXPECT_EQ(m.rfind(kFile + ": gltf: ", 0), 0u) << m;
  EXPECT_NE(m.find("no_such_scene"), std::string::npos);
}

TEST_F(SceneFileOnDisk, missing_file_is_an_error_naming_it) {
  std::string path = (dir_ / "absent.scene.json").string();
  core::Result<core::Scene> r = core::load_scene_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, path + ": no such file");
}

TEST_F(SceneFileOnDisk, directory_is_not_read_as_a_file) {
  fs::create_directories(dir_ / "a.scene.json");
  core::Result<core::Scene> r = core::load_scene_file((dir_ / "a.scene.json").string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, (dir_ / "a.scene.json").string() + ": is a directory, not a file");
}

TEST_F(SceneFileOnDisk, file_over_64_mib_is_refused_before_reading) {
  std::string path = write("huge.scene.json", "{");
  fs::resize_file(path, core::kMaxSceneFileBytes + 1);  // sparse: costs no disk
  core::Result<core::Scene> r = core::load_scene_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, path + ": is 67108865 bytes, over the limit of 64 MiB");
}

TEST_F(SceneFileOnDisk, error_in_file_on_disk_names_its_path) {
  std::string path = write("typo.scene.json", box_scene(R"("sunn": {})"));
  core::Result<core::Scene> r = core::load_scene_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind(path + ": sunn: unknown key", 0), 0u) << r.error().message;
}

}  // namespace
