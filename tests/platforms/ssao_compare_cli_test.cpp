// `twinlight bench --ssao-compare`: one run times off, vo, points and horizon on the same scene and
// measures each against its ray-cast reference; the JSON has a finite RMSE for every SSAO method
// and the plot is a real PNG. It asserts no timing (the machine is shared).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scene_io/image_io.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using testing_gl::run_cli;

TEST(SsaoCompareCli, prints_the_table_and_writes_json_and_plot_for_every_method) {
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "ssao_compare_cli";
  fs::create_directories(dir);
  const std::string json = (dir / "compare.json").string(), png = (dir / "compare.png").string();
  fs::remove(json);
  fs::remove(png);
  std::string out;
  ASSERT_EQ(run_cli("bench --ssao-compare --backend modern --platform egl --size 96x72 --frames 2 "
                    "--json " +
                        json + " --plot " + png,
                    &out),
            0)
      << out;
  std::printf("%s", out.c_str());
  EXPECT_NE(out.find("RMSE ao"), std::string::npos) << out;
  EXPECT_NE(out.find("error in v (the picture's visibility)"), std::string::npos) << out;

  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  ASSERT_EQ(j.at("methods").size(), 5u);
  std::vector<std::string> names;
  for (const auto& m : j.at("methods")) {
    const std::string name = m.at("method").get<std::string>();
    names.push_back(name);
    EXPECT_TRUE(m.at("frame_ms").is_number()) << name;
    if (name == "off") continue;
    for (const char* key : {"ssao_ms", "bilateral_ms", "rmse_raw", "rmse", "rmse_v"}) {
      ASSERT_TRUE(m.at(key).is_number()) << name << " " << key;
      const double v = m.at(key).get<double>();
      EXPECT_TRUE(std::isfinite(v) && v >= 0) << name << " " << key << " " << v;
    }
    // Every error is an error of a few hundredths, not a broken pass (a flat 0 or 1 gives ~0.5).
    EXPECT_LT(m.at("rmse").get<double>(), 0.3) << name;
    // The split: sampling and bias, each in ao and in the picture's visibility v.
    for (const char* part : {"sampling", "bias"}) {
      for (const char* q : {"ao", "v"}) {
        ASSERT_TRUE(m.at(part).at(q).is_number()) << name << " " << part << " " << q;
        EXPECT_LT(m.at(part).at(q).get<double>(), 0.3) << name << " " << part << " " << q;
      }
    }
    EXPECT_FALSE(m.at("dense_limit").get<std::string>().empty()) << name;
    EXPECT_EQ(m.at("against").get<std::string>(),
              name == "horizon" ? "ao_cosine_truth" : "ao_truth");
  }
  EXPECT_EQ(names, (std::vector<std::string>{"off", "vo", "vo_plain", "points", "horizon"}));

  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 2000u);
  int w = 0, h = 0;
  auto image = core::read_image_float(png, &w, &h);
  ASSERT_TRUE(image) << image.error().message;
  // Not blank: the plot has both light (background) and dark (axes, text) pixels.
  float lo = 1, hi = 0;
  for (float v : image->data) lo = std::min(lo, v), hi = std::max(hi, v);
  std::printf("plot %s: %d x %d, %ju bytes, values %.2f..%.2f\n", png.c_str(), w, h,
              std::uintmax_t(fs::file_size(png)), lo, hi);
  EXPECT_EQ(w, 720);
  EXPECT_LT(lo, 0.3f);
  EXPECT_GT(hi, 0.9f);
}

TEST(SsaoCompareCli, plot_without_compare_is_one_line_of_bad_input) {
  std::string out;
  EXPECT_EQ(run_cli("bench --plot /tmp/x.png", &out), 2) << out;
  EXPECT_NE(out.find("--ssao-compare"), std::string::npos) << out;
}

}  // namespace
