// RIG.environment through the real command line: `twinlight sh` prints the map's E(n)/pi as for
// other rigs, and each bad map (not 2:1, a NaN or negative texel, an 8-bit PNG, a missing file, a
// path outside the scene's folder) is one line naming the file and the key path, exit 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "core/scene_io/scene_loader.hpp"
#include "core/sh/rig.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

class EnvironmentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder a test: ctest runs them in parallel.
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(TWINLIGHT_OUT) / ("environment_cli_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // A w x h float map of constant `value`, with texel (1, 1) set to `odd`.
  std::string write_map(const std::string& name, int w, int h, float value, float odd,
                        OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT) {
    const std::string path = (dir_ / name).string();
    std::vector<float> px(size_t(w) * h * 3, value);
    px[(size_t(1) * w + 1) * 3] = odd;
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out) << path;
    if (!out) return path;
    EXPECT_TRUE(out->open(path, OIIO::ImageSpec(w, h, 3, type)));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
    return path;
  }
  std::string scene_for(const std::string& image) {
    const fs::path file = dir_ / "env.scene.json";
    std::ofstream(file)
        << R"({"gltf": "builtin:default", "rigs": {"light": {"environment": {"image": ")" << image
        << R"("}}}})";
    return file.string();
  }
  fs::path dir_;
};

TEST_F(EnvironmentCli, sh_prints_the_maps_E_over_pi) {
  write_map("grey.exr", 64, 32, 0.75f, 0.75f);
  std::string out;
  ASSERT_EQ(
      run_cli("sh --scene " + scene_for("grey.exr") + " --normal 0,1,0 --normal 1,-1,0.5", &out), 0)
      << out;
  std::printf("%s", out.c_str());
  // A constant sky: E/pi = L for every normal.
  float x, y, z, r, g, b;
  ASSERT_EQ(std::sscanf(out.c_str(), "%f %f %f %f %f %f", &x, &y, &z, &r, &g, &b), 6) << out;
  EXPECT_NEAR(r, 0.75f, 1e-5f);
  EXPECT_NEAR(b, 0.75f, 1e-5f);
  EXPECT_EQ(lines(out), 2);
  // The CC0 map of the docs: what the command prints is core's rig_to_sh.
  const std::string duck = std::string(TWINLIGHT_TEST_SCENES) + "/duck_venice.scene.json";
  ASSERT_EQ(run_cli("sh --allow-outside-files --scene " + duck + " --normal 0,1,0", &out), 0)
      << out;
  core::LoadOptions allow;
  allow.allow_outside_files = true;
  auto scene = core::load_scene(duck, allow);
  ASSERT_TRUE(scene.ok());
  const glm::vec3 e = core::sh_eval(core::rig_to_sh(scene->light_rig), {0, 1, 0});
  ASSERT_EQ(std::sscanf(out.c_str(), "%f %f %f %f %f %f", &x, &y, &z, &r, &g, &b), 6) << out;
  EXPECT_NEAR(r, e.r, 1e-5f);
  EXPECT_NEAR(g, e.g, 1e-5f);
  EXPECT_NEAR(b, e.b, 1e-5f);
}

TEST_F(EnvironmentCli, bad_maps_exit_2_with_one_line_naming_the_file_and_the_key_path) {
  write_map("square.exr", 32, 32, 1.0f, 1.0f);
  write_map("nan.exr", 64, 32, 1.0f, std::nanf(""));
  write_map("negative.exr", 64, 32, 1.0f, -2.0f);
  write_map("ldr.png", 64, 32, 0.5f, 0.5f, OIIO::TypeDesc::UINT8);
  struct Case {
    std::string image, problem;
  };
  const Case cases[] = {
      {"square.exr", "not a 2:1 lat-long map of at least 8x4 texels: 32x32"},
      {"nan.exr", "texel (1, 1) is NaN"},
      {"negative.exr", "texel (1, 1) is negative"},
      {"ldr.png", "not an HDR image (uint8 texels"},
      {"missing.hdr", "missing.hdr: no such file"},
      {"../outside.hdr",
       "refused: '..' leaves the scene file's folder (--allow-outside-files allows it)"},
  };
  for (const Case& c : cases) {
    const std::string scene = scene_for(c.image);
    for (const std::string& command :
         {"sh --normal 0,1,0 --scene " + scene,
          "render --size 32x24 --out " + (dir_ / "x.png").string() + " --scene " + scene}) {
      std::string out;
      EXPECT_EQ(run_cli(command, &out), 2) << command << "\n" << out;
      EXPECT_EQ(lines(out), 1) << out;
      EXPECT_EQ(out.rfind("twinlight: " + scene + ": rigs.light.environment.image: ", 0), 0u)
          << out;
      EXPECT_NE(out.find(c.problem), std::string::npos) << out;
    }
    std::string out;
    run_cli("sh --normal 0,1,0 --scene " + scene, &out);
    std::printf("  %s", out.c_str());
  }
}

}  // namespace
