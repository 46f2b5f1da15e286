// The command line on the null backend: render, bench and their checks run with no GL context at
// all (EGL disabled, no platform opened), so the CLI's own logic is tested apart from any driver.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/scene_io/image_io.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, platform::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

// No GL may be reached: EGL is disabled and the null backend opens no platform.
const std::string kNoGl = "TWINLIGHT_DISABLE_EGL=1";

fs::path out_dir(const char* name) {
  const fs::path d = fs::path(TWINLIGHT_OUT) / "null_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(NullCli, render_writes_the_frame_and_every_aov_it_was_asked_for) {
  const fs::path d = out_dir("render");
  std::string out;
  const std::string args = "render --backend null --size 64x48 --aov depth,ambient,shadow --out " +
                           (d / "c.png").string() + " --aov-dir " + d.string();
  ASSERT_EQ(run_cli(args, &out, kNoGl), 0) << out;
  EXPECT_NE(out.find("backend null"), std::string::npos) << out;
  int w = 0, h = 0;
  auto img = core::read_image_float((d / "c.png").string(), &w, &h);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 48);
  for (const char* a : {"depth", "ambient", "shadow"})
    EXPECT_TRUE(fs::exists(d / (std::string(a) + ".exr"))) << a;
  EXPECT_FALSE(fs::exists(d / "normal.exr"));
}

TEST(NullCli, bench_json_names_the_backend_its_passes_and_the_culling) {
  const fs::path d = out_dir("bench");
  std::string out;
  const std::string json = (d / "bench.json").string();
  ASSERT_EQ(run_cli("bench --backend null --frames 2 --size 80x60 --json " + json, &out, kNoGl), 0)
      << out;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("backend"), "null");
  EXPECT_EQ(j.at("frames"), 2);
  EXPECT_TRUE(j.at("passes").contains("main"));
  EXPECT_TRUE(j.at("passes").contains("shadow_cascade_1"));
  EXPECT_GT(j.at("culling").at("main_drawn").get<double>(), 0.0);
}

TEST(NullCli, its_checks_are_the_gl_backends_one_line_exit_2) {
  std::string out;
  EXPECT_EQ(run_cli("render --backend null --ssao off --aov ao --out /dev/null", &out, kNoGl), 2)
      << out;
  // One whole line on stderr (stdout has said which backend opened).
  EXPECT_NE(out.find("twinlight: null backend: AOV 'ao' needs SSAO in the plan\n"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_cli("render --backend vulkan", &out, kNoGl), 2) << out;
  EXPECT_NE(out.find("not auto, modern, legacy or null"), std::string::npos) << out;
  EXPECT_EQ(run_cli("render --backend null --platform wii", &out, kNoGl), 2) << out;
  EXPECT_NE(out.find("not auto, egl or osmesa"), std::string::npos) << out;
}

}  // namespace
