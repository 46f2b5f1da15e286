// The report page: written by `twinlight report`, every <img> on it exists and decodes with OIIO,
// and headless Chromium renders it with no broken image (the page's own script sets
// document.title to "report ok: N images" once every image has naturalWidth > 0). A missing
// chromium FAILS the test. Also the shared plot module on its own.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include "core/image_io.hpp"
#include "gl_test_support.hpp"
#include "platforms/cli/plot_png.hpp"

namespace {

namespace fs = std::filesystem;
using namespace testing_gl;

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

bool have_chromium() {
  return std::system("command -v chromium >/dev/null 2>&1") == 0;
}

std::string chromium(const std::string& args) {
  const fs::path profile = fs::path(TWINLIGHT_OUT) / "chromium_profile";
  std::string out;
  const std::string cmd =
      "chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-dev-shm-usage --user-data-dir=" +
      profile.string() + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

TEST(Report, PageRendersInHeadlessChromiumWithNoBrokenImage) {
  ASSERT_TRUE(have_chromium())
      << "chromium is not installed (Debian package chromium; run setup.sh)";
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "report";
  fs::remove_all(dir);
  std::string log;
  const int rc = run_cli(
      "report --scene builtin:default --size 320x240 --truth-samples 16 --out-dir " + dir.string(),
      &log);
  std::printf("%s", log.c_str());
  ASSERT_EQ(rc, 0) << log;
  const std::string html = read_text(dir / "index.html");
  ASSERT_FALSE(html.empty());

  // Every image the page names exists beside it and decodes.
  const std::regex img("<img src=\"([^\"]+)\"");
  std::set<std::string> srcs;
  size_t count = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it, ++count) {
    const std::string src = (*it)[1];
    srcs.insert(src);
    int w = 0, h = 0;
    auto decoded = core::read_image_float((dir / src).string(), &w, &h);
    EXPECT_TRUE(decoded.ok()) << src << ": " << (decoded ? "" : decoded.error().message);
    EXPECT_GT(w, 0);
    EXPECT_GT(h, 0);
  }
  std::printf("[report] %zu <img> on the page, all decode with OIIO\n", count);
  for (const char* must : {"color_modern.png", "color_legacy.png", "diff_color_x10.png",
                           "ambient_modern.png", "depth_legacy.png", "plot_ssao_error_ms.png",
                           "plot_passes_modern.png", "plot_passes_legacy.png", "ao_truth.png"})
    EXPECT_TRUE(srcs.count(must)) << "the page lacks " << must;
  EXPECT_NE(html.find("ambient, front"), std::string::npos);
  EXPECT_GE(count, 15u);

  // Chromium runs the page's check after load.
  const std::string url = "file://" + fs::absolute(dir / "index.html").string();
  const std::string dom = chromium("--virtual-time-budget=10000 --dump-dom " + url);
  std::smatch title;
  ASSERT_TRUE(std::regex_search(dom, title, std::regex("<title>([^<]*)</title>")))
      << "chromium gave no DOM: " << dom.substr(0, 400);
  std::printf("[report] chromium: document.title = \"%s\"\n", title[1].str().c_str());
  EXPECT_EQ(title[1].str(), "report ok: " + std::to_string(count) + " images");

  // And it paints: a screenshot of the page decodes and is not blank.
  const fs::path shot = dir / "page.png";
  chromium("--window-size=1280,1600 --hide-scrollbars --screenshot=" + shot.string() + " " + url);
  int w = 0, h = 0;
  auto png = core::read_image_float(shot.string(), &w, &h);
  ASSERT_TRUE(png.ok()) << "chromium wrote no screenshot";
  EXPECT_EQ(w, 1280);
  size_t dark = 0;
  for (size_t i = 0; i < png->data.size(); i += png->channels) dark += png->data[i] < 0.5f;
  std::printf("[report] screenshot %dx%d, %zu dark pixels\n", w, h, dark);
  EXPECT_GT(dark, 10000u);
}

TEST(Report, PlotsDrawTheirMarksAndBars) {
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "plots";
  platform::plot::ScatterDesc s{"t", "ms", "error", {}};
  s.series.push_back({"a", {{1.0, 0.5}}, {1.0f, 0.0f, 0.0f}});
  s.series.push_back({"b", {{2.0, 1.0}, {3.0, 0.25}}, {0.0f, 0.0f, 1.0f}});
  ASSERT_TRUE(platform::plot::write_scatter_png(s, (dir / "scatter.png").string()).ok());
  platform::plot::BarDesc b{"passes", "ms", {{"depth", 2.0}, {"main", 8.0}}};
  ASSERT_TRUE(platform::plot::write_bar_png(b, (dir / "bars.png").string()).ok());
  int w = 0, h = 0;
  auto img = core::read_image_float((dir / "scatter.png").string(), &w, &h);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(w, 720);
  EXPECT_EQ(h, 480);
  size_t red = 0, blue = 0;
  for (size_t i = 0; i < img->data.size(); i += img->channels) {
    red += img->data[i] > 0.9f && img->data[i + 1] < 0.1f && img->data[i + 2] < 0.1f;
    blue += img->data[i] < 0.1f && img->data[i + 1] < 0.1f && img->data[i + 2] > 0.9f;
  }
  std::printf("[plot] scatter: %zu red marker px, %zu blue px (markers, line, legend)\n", red,
              blue);
  EXPECT_GT(red, 40u);
  EXPECT_GT(blue, red);
  // Errors are values: no finite point, no bar.
  platform::plot::ScatterDesc empty{"t", "x", "y", {}};
  EXPECT_FALSE(platform::plot::write_scatter_png(empty, (dir / "no.png").string()).ok());
  EXPECT_FALSE(platform::plot::write_bar_png({}, (dir / "no.png").string()).ok());
}

}  // namespace
