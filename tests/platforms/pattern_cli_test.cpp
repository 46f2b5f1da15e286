// `twinlight pattern`: the JSON and the picture it writes are core's default pattern, and bad
// input is one line with exit 2.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scene_io/image_io.hpp"
#include "core/ssao/ssao_pattern.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

TEST(PatternCli, writes_the_default_pattern_as_json_and_a_512_picture) {
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "pattern_cli";
  fs::create_directories(dir);
  const std::string json = (dir / "pattern.json").string(), png = (dir / "pattern.png").string();
  fs::remove(json);
  fs::remove(png);
  std::string out;
  ASSERT_EQ(run_cli("pattern --pairs 3 --json " + json + " --png " + png, &out), 0) << out;
  std::printf("%s", out.c_str());
  EXPECT_NE(out.find("spread"), std::string::npos) << out;

  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  const core::SsaoPattern& p = core::default_ssao_pattern();
  EXPECT_EQ(j.at("pairs").get<int>(), p.pairs);
  EXPECT_EQ(j.at("raster").get<int>(), p.raster);
  ASSERT_EQ(j.at("points").size(), p.points.size());
  ASSERT_EQ(j.at("volume").size(), p.volume.size());
  for (size_t k = 0; k < p.points.size(); ++k) {
    EXPECT_EQ(j["points"][k][0].get<float>(), p.points[k].x) << k;
    EXPECT_EQ(j["points"][k][1].get<float>(), p.points[k].y) << k;
    EXPECT_EQ(j["volume"][k].get<float>(), p.volume[k]) << k;
  }
  EXPECT_EQ(j.at("spread").get<float>(), p.spread);

  int w = 0, h = 0;
  auto img = core::read_image_float(png, &w, &h);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(w, 512);
  EXPECT_EQ(h, 512);
}

TEST(PatternCli, pairs_0_is_bad_input_exit_2_with_one_line) {
  std::string out;
  EXPECT_EQ(run_cli("pattern --pairs 0", &out), 2) << out;
  std::printf("%s", out.c_str());
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.find('\n'), out.size() - 1) << out;
  EXPECT_EQ(out.rfind("twinlight: ", 0), 0u) << out;
}

}  // namespace
