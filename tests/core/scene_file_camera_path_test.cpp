// The scene file's `camera_path` (core/scene_io/scene_file.hpp): its keys read in order, the scene
// camera left as the still view, and every bad path a one-line error naming the file and the key
// path.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/scene_io/scene_file.hpp"

using namespace twinlight;  // core::

namespace {

const std::string kFile = "test.scene.json";

core::Result<core::Scene> parse(const std::string& body) {
  return core::parse_scene_json(R"({"gltf": "builtin:default", )" + body + "}", kFile, "");
}

std::string error_of(const std::string& body) {
  core::Result<core::Scene> r = parse(body);
  EXPECT_FALSE(r.ok()) << "expected an error for: " << body;
  if (r.ok()) return "";
  std::printf("  error: %s\n", r.error().message.c_str());
  EXPECT_EQ(r.error().kind, core::ErrorKind::kBadInput);
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "an error is one line";
  return r.error().message;
}

const char* kTwoKeys = R"("camera_path": [
    {"position": [1, 2, 3], "target": [0, 1, 0], "time": 0.5},
    {"position": [-4, 2.5, 6], "target": [0.5, 1, -1], "time": 4}])";

TEST(SceneFileCameraPath, keys_are_read_in_order_and_the_camera_stays_the_still_view) {
  auto r = parse(std::string(R"("camera": {"fov_y_deg": 45, "near": 0.2}, )") + kTwoKeys);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->camera_path.keys.size(), 2u);
  const core::CameraKey& a = r->camera_path.keys[0];
  const core::CameraKey& b = r->camera_path.keys[1];
  EXPECT_EQ(a.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(a.target, glm::vec3(0, 1, 0));
  EXPECT_EQ(a.time, 0.5f);
  EXPECT_EQ(b.position, glm::vec3(-4, 2.5f, 6));
  EXPECT_EQ(b.target, glm::vec3(0.5f, 1, -1));
  EXPECT_EQ(b.time, 4.0f);
  // The camera key and builtin:default's own camera are untouched by the path.
  EXPECT_EQ(r->camera.fov_y_deg, 45.0f);
  EXPECT_EQ(r->camera.near, 0.2f);
  EXPECT_EQ(r->camera.position, glm::vec3(3.4f, 3.4f, 8.4f));
}

TEST(SceneFileCameraPath, a_scene_without_the_key_has_no_path) {
  auto r = parse(R"("settings": {"exposure": 1})");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->camera_path.empty());
}

TEST(SceneFileCameraPath, the_views_up_is_the_camera_keys) {
  // Straight down: refused with builtin:default's up [0, 1, 0], read with an up along -z.
  const std::string down = R"("camera_path": [
      {"position": [0, 9, 0], "target": [0, 0, 0], "time": 0},
      {"position": [1, 9, 0], "target": [1, 0, 0], "time": 1}])";
  std::string m = error_of(down);
  EXPECT_EQ(m, kFile + ": camera_path[0].target: the view from position is parallel to camera.up");
  auto r = parse(R"("camera": {"up": [0, 0, -1]}, )" + down);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->camera_path.keys.size(), 2u);
}

TEST(SceneFileCameraPath, every_bad_path_names_its_key_path_and_problem) {
  const std::string k0 = R"({"position": [1, 2, 3], "target": [0, 1, 0], "time": 0})";
  const std::string k1 = R"({"position": [2, 2, 3], "target": [0, 1, 0], "time": 1})";
  struct Case {
    std::string path;
    const char* expected;
  };
  const Case cases[] = {
      {"{}", "camera_path: expected an array of keyframes, got object"},
      {"[]", "camera_path: needs at least 2 keyframes, got 0"},
      {"[" + k0 + "]", "camera_path: needs at least 2 keyframes, got 1"},
      {"[" + k0 + ", 3]", "camera_path[1]: expected an object, got number"},
      {R"([{"position": [1, 2, 3], "target": [0, 1, 0], "time": 0, "fov_y_deg": 40}, )" + k1 + "]",
       "camera_path[0].fov_y_deg: unknown key (expected one of: position, target, time)"},
      {"[" + k0 + R"(, {"target": [0, 1, 0], "time": 1}])",
       "camera_path[1].position: required key is missing"},
      {"[" + k0 + R"(, {"position": [2, 2, 3], "time": 1}])",
       "camera_path[1].target: required key is missing"},
      {"[" + k0 + R"(, {"position": [2, 2, 3], "target": [0, 1, 0]}])",
       "camera_path[1].time: required key is missing"},
      {"[" + k0 + R"(, {"position": [2, 2], "target": [0, 1, 0], "time": 1}])",
       "camera_path[1].position: expected an array of 3 numbers, got 2 elements"},
      {"[" + k0 + R"(, {"position": [2, 2, 3], "target": [0, 1, 0], "time": "1"}])",
       "camera_path[1].time: expected a number, got string"},
      {"[" + k0 + R"(, {"position": [2, 2, 3], "target": [0, 1e39, 0], "time": 1}])",
       "camera_path[1].target[1]: number 1e+39 is out of range for a 32-bit float"},
      {"[" + k0 + R"(, {"position": [2, 2, 3], "target": [0, 1, 0], "time": 1e999}])",
       "camera_path[1].time: "},  // nlohmann's own overflow error, under the key path
      {"[" + k0 + R"(, {"position": [2, 2, 3], "target": [0, 1, 0], "time": NaN}])",
       "camera_path[1].time: invalid JSON at byte"},
      {"[" + k0 + R"(, {"position": [2, Infinity, 3], "target": [0, 1, 0], "time": 1}])",
       "camera_path[1].position[1]: invalid JSON at byte"},
      {R"([{"position": [1, 2, 3], "target": [0, 1, 0], "time": -1}, )" + k1 + "]",
       "camera_path[0].time: must be >= 0, got -1"},
      {"[" + k1 + ", " + k1 + "]",
       "camera_path[1].time: must be greater than camera_path[0].time (1), got 1"},
      {"[" + k1 + ", " + k0 + "]",
       "camera_path[1].time: must be greater than camera_path[0].time (1), got 0"},
      {"[" + k0 + R"(, {"position": [0, 1, 0], "target": [0, 1, 0], "time": 1}])",
       "camera_path[1].target: equals the keyframe's position"},
      {"[" + k0 +
           R"(, {"position": [2, 2, 3], "position": [2, 2, 3], "target": [0, 1, 0], "time": 1}])",
       "camera_path[1].position: duplicate key"},
      {"[" + k0 + ", " + k1 + ", " + k0 + "]",
       "camera_path[2].time: must be greater than camera_path[1].time (1), got 0"},
  };
  for (const Case& c : cases) {
    const std::string m = error_of(R"("camera_path": )" + c.path);
    EXPECT_EQ(m.rfind(kFile + ": " + c.expected, 0), 0u) << c.path << " -> " << m;
  }
  // An unknown top-level key still lists camera_path among those allowed.
  const std::string m = error_of(R"("camera_paths": [])");
  EXPECT_NE(m.find("camera, camera_path, sun"), std::string::npos) << m;
}

}  // namespace
