// The command line's scene options: --allow-outside-files (render, sh, bench) lets a glTF's
// buffer come from outside its folder, refused by default with one line and exit 2; --camera NAME
// picks a glTF camera, and an unknown name lists the known ones.
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

// Box.gltf copied to a temp folder with its buffer named by absolute path (outside the folder),
// and two perspective cameras on nodes.
class CliSceneOptions : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(TWINLIGHT_OUT) / "cli_scene_options";
    fs::create_directories(dir_);
    std::ifstream in(TWINLIGHT_ASSETS "/models/Box/Box.gltf");
    nlohmann::json j = nlohmann::json::parse(in);
    j["buffers"][0]["uri"] = fs::absolute(TWINLIGHT_ASSETS "/models/Box/Box0.bin").string();
    j["cameras"] = nlohmann::json::parse(R"([
        {"type": "perspective", "name": "front", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 50}},
        {"type": "perspective", "name": "side", "perspective": {"yfov": 0.8, "znear": 0.1}}])");
    j["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 4}}});
    j["nodes"].push_back(
        {{"camera", 1}, {"translation", {4, 0, 0}}, {"rotation", {0, 0.70710678, 0, 0.70710678}}});
    j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 2);
    j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
    gltf_ = (dir_ / "box_outside.gltf").string();
    std::ofstream(gltf_) << j.dump();
    png_ = (dir_ / "out.png").string();
  }
  fs::path dir_;
  std::string gltf_, png_;
};

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST_F(CliSceneOptions, outside_buffer_is_refused_unless_allowed_on_render_sh_and_bench) {
  std::string out;
  const std::string render = "render --scene " + gltf_ + " --size 64x48 --out " + png_;
  EXPECT_EQ(run_cli(render, &out), 2) << out;
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("refused: an absolute path is outside the model's folder"), std::string::npos)
      << out;
  std::printf("  refused: %s", out.c_str());
  EXPECT_EQ(run_cli(render + " --allow-outside-files", &out), 0) << out;
  const std::string sh = "sh --scene " + gltf_ + " --normal 0,1,0";
  EXPECT_EQ(run_cli(sh, &out), 2) << out;
  EXPECT_EQ(run_cli(sh + " --allow-outside-files", &out), 0) << out;
  const std::string bench = "bench --scene " + gltf_ + " --size 32x24 --frames 1";
  EXPECT_EQ(run_cli(bench, &out), 2) << out;
  EXPECT_EQ(run_cli(bench + " --allow-outside-files", &out), 0) << out;
}

TEST_F(CliSceneOptions, camera_picks_a_gltf_camera_by_name_and_lists_the_known_ones) {
  std::string out;
  const std::string render =
      "render --allow-outside-files --scene " + gltf_ + " --size 64x48 --out " + png_;
  EXPECT_EQ(run_cli(render + " --camera front", &out), 0) << out;
  EXPECT_EQ(run_cli(render + " --camera side", &out), 0) << out;
  EXPECT_EQ(run_cli(render + " --camera top", &out), 2) << out;
  EXPECT_EQ(lines(out), 1) << out;
  EXPECT_NE(out.find("--camera top: " + gltf_ + " has no camera of that name (known: front, side)"),
            std::string::npos)
      << out;
  EXPECT_EQ(
      run_cli("render --scene builtin:default --size 64x48 --out " + png_ + " --camera x", &out),
      2);
  EXPECT_NE(out.find("has no camera of that name (it has no cameras)"), std::string::npos) << out;
}

}  // namespace
