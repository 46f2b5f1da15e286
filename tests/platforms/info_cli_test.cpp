// `twinlight info` prints the settings that depend on a scene's size as the scene resolves them,
// and where each came from: builtin:default's own, a glTF's from its size, a scene file's own.
#include <filesystem>
#include <fstream>

#include "gl_test_support.hpp"

namespace {

using testing_gl::run_cli;

TEST(InfoCli, prints_the_radius_and_shadow_reach_and_where_they_came_from) {
  std::string out;
  ASSERT_EQ(run_cli("info --scene builtin:default", &out), 0) << out;
  EXPECT_NE(out.find("ssao radius 0.5 (default)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("shadows max_distance 80 (default)\n"), std::string::npos) << out;

  // The Box is a unit cube: its diagonal is sqrt(3), in builtin:default's proportions.
  ASSERT_EQ(run_cli("info --scene " TWINLIGHT_ASSETS "/models/Box/Box.gltf", &out), 0) << out;
  EXPECT_NE(out.find("ssao radius 0.03015 (from the scene's size)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("shadows max_distance 4.824 (from the scene's size)\n"), std::string::npos)
      << out;

  std::filesystem::create_directories(TWINLIGHT_OUT);
  const std::filesystem::path scene = std::filesystem::path(TWINLIGHT_OUT) / "info_box.scene.json";
  std::ofstream(scene) << R"({"gltf": ")" TWINLIGHT_ASSETS R"(/models/Box/Box.gltf",
      "settings": {"ssao": {"radius": 0.25}}})";
  ASSERT_EQ(run_cli("info --scene " + scene.string(), &out), 0) << out;
  EXPECT_NE(out.find("ssao radius 0.25 (set)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("shadows max_distance 4.824 (from the scene's size)\n"), std::string::npos)
      << out;
}

// A frame a pixel wide used to take the legacy shadow map through 262,144 framebuffer tiles.
TEST(ReportCli, a_one_pixel_report_finishes) {
  std::string out;
  const std::string dir = std::string(TWINLIGHT_OUT) + "/report_1x1";
  EXPECT_EQ(run_cli("report --size 1x1 --truth-samples 1 --out-dir " + dir, &out, "timeout 300"), 0)
      << out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/index.html")) << out;
}

}  // namespace
