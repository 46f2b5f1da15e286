// The scene file's camera_path through the real command line: `demo --headless` renders frame i
// of n at the path's time t0 + (t_end - t0) i / (n - 1), each frame byte for byte a `render` of the
// same scene with its camera set to that pose (legacy backend); `bench --path` follows it, records
// it in the JSON, and refuses a scene without one.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "core/base/camera_path.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, platform::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

// Keys at 0, 2 and 5 s: over 6 frames, frame i is at t = i s, and frames 0, 2 and 5 are the keys.
const std::string kFlythrough = TWINLIGHT_TEST_SCENES "/flythrough.scene.json";
const std::string kNoGl = "TWINLIGHT_DISABLE_EGL=1";

fs::path out_dir(const char* name) {
  const fs::path d = fs::path(TWINLIGHT_OUT) / "camera_path_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

nlohmann::json vec3(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

TEST(CameraPathCli, headless_demo_frames_are_renders_of_the_path_poses) {
  const fs::path d = out_dir("demo");
  const std::string size = " --size 160x120 --backend legacy";
  std::string log;
  ASSERT_EQ(run_cli("demo --headless --frames 6 --scene " + kFlythrough + size + " --out-dir " +
                        (d / "frames").string(),
                    &log),
            0)
      << log;
  EXPECT_NE(log.find("demo wrote 6 frames along the scene's camera_path (3 keys)"),
            std::string::npos)
      << log;

  auto scene = core::load_scene(kFlythrough);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const nlohmann::json file = read_json(kFlythrough);
  const nlohmann::json& keys = file.at("camera_path");
  std::string previous;
  for (int i = 0; i < 6; ++i) {
    // The pose to expect: at a key, the file's own numbers; between keys, the evaluated path.
    const int key = i == 0 ? 0 : i == 2 ? 1 : i == 5 ? 2 : -1;
    const core::CameraPose pose = core::camera_path_pose(scene->camera_path, float(i));
    nlohmann::json still = file;
    still.erase("camera_path");
    still["camera"]["position"] = key >= 0 ? keys[key].at("position") : vec3(pose.position);
    still["camera"]["target"] = key >= 0 ? keys[key].at("target") : vec3(pose.target);
    const fs::path still_file = d / ("still_" + std::to_string(i) + ".scene.json");
    std::ofstream(still_file) << still.dump();
    const fs::path png = d / ("render_" + std::to_string(i) + ".png");
    ASSERT_EQ(
        run_cli("render --scene " + still_file.string() + size + " --out " + png.string(), &log), 0)
        << log;
    const std::string frame = read_bytes(d / "frames" / ("frame_000" + std::to_string(i) + ".png"));
    const std::string render = read_bytes(png);
    ASSERT_FALSE(frame.empty()) << "frame " << i;
    EXPECT_TRUE(frame == render) << "frame " << i
                                 << " is not the render of the path's pose at t = " << i << " ("
                                 << frame.size() << " against " << render.size() << " bytes)";
    EXPECT_NE(frame, previous) << "frame " << i << " did not move";
    previous = frame;
  }
  std::printf("[camera_path] 6 headless frames byte-identical to renders of the path's poses\n");
}

TEST(CameraPathCli, headless_demo_without_a_path_keeps_the_builtin_orbit) {
  const fs::path d = out_dir("orbit");
  std::string log;
  ASSERT_EQ(
      run_cli("demo --headless --frames 2 --size 64x48 --backend legacy --out-dir " + d.string(),
              &log),
      0)
      << log;
  EXPECT_NE(log.find("demo wrote 2 frames along the builtin orbit"), std::string::npos) << log;
}

// A path that looks up into the empty sky: every benched frame that follows it draws nothing.
TEST(CameraPathCli, bench_path_follows_the_path_and_says_so_in_the_json) {
  const fs::path d = out_dir("bench");
  nlohmann::json sky = {{"gltf", "builtin:default"},
                        {"camera_path",
                         {{{"position", {0, 50, 0}}, {"target", {0.3, 60, 0}}, {"time", 1}},
                          {{"position", {5, 50, 0}}, {"target", {5, 60, 0.3}}, {"time", 3}}}}};
  const fs::path sky_file = d / "sky.scene.json";
  std::ofstream(sky_file) << sky.dump();
  const std::string bench = "bench --backend null --frames 3 --size 80x60 --scene ";
  std::string out;
  const fs::path with = d / "with.json", without = d / "without.json";
  ASSERT_EQ(run_cli(bench + sky_file.string() + " --path --json " + with.string(), &out, kNoGl), 0)
      << out;
  ASSERT_EQ(run_cli(bench + sky_file.string() + " --json " + without.string(), &out, kNoGl), 0)
      << out;
  const nlohmann::json a = read_json(with), b = read_json(without);
  EXPECT_EQ(a.at("camera_path").at("keys"), 2);
  EXPECT_EQ(a.at("camera_path").at("start_s"), 1.0);
  EXPECT_EQ(a.at("camera_path").at("end_s"), 3.0);
  EXPECT_TRUE(b.at("camera_path").is_null());
  EXPECT_EQ(a.at("culling").at("main_drawn"), 0.0) << "a benched frame did not look at the sky";
  EXPECT_GT(b.at("culling").at("main_drawn").get<double>(), 0.0);
  ASSERT_EQ(run_cli(bench + kFlythrough + " --path --json " + with.string(), &out, kNoGl), 0)
      << out;
  EXPECT_EQ(read_json(with).at("camera_path").at("keys"), 3);
}

TEST(CameraPathCli, bench_path_without_a_path_is_one_line_and_exit_2) {
  std::string out;
  EXPECT_EQ(run_cli("bench --backend null --frames 1 --size 32x24 --path", &out, kNoGl), 2) << out;
  EXPECT_EQ(out, "twinlight: --path: builtin:default has no camera_path (a scene file key)\n");
  EXPECT_EQ(run_cli("bench --backend null --frames 1 --path --ssao-compare --scene " + kFlythrough,
                    &out, kNoGl),
            2)
      << out;
  EXPECT_EQ(
      out,
      "twinlight: --path times the plain bench: not with --ssao-compare or --shadow-compare\n");
}

}  // namespace
