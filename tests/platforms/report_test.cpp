// The report page: written by `twinlight report`, every <img> on it exists and decodes with OIIO,
// and headless Chromium renders it with no broken image (the page's own script sets
// document.title to "report ok: N images" once every image has naturalWidth > 0), its plots are
// inline <svg> with <text> labels (no plot PNG beside it). A missing chromium FAILS the test. Also
// the shared plot module on its own (PNG and SVG).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include "core/scene_io/image_io.hpp"
#include "gl_test_support.hpp"
#include "platforms/apps/plot/plot_png.hpp"
#include "platforms/apps/plot/plot_svg.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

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
                           "ambient_modern.png", "depth_legacy.png", "ao_truth.png"})
    EXPECT_TRUE(srcs.count(must)) << "the page lacks " << must;
  // The plots are inline SVG, each a complete <svg> with its title as <text>, and no plot is a
  // file any more.
  std::set<std::string> svgs;
  for (size_t at = html.find("<svg "); at != std::string::npos; at = html.find("<svg ", at + 1)) {
    const size_t end = html.find("</svg>", at);
    ASSERT_NE(end, std::string::npos) << "an <svg> is not closed";
    const std::string svg = html.substr(at, end - at);
    const size_t id_at = svg.find(" id=\"");
    ASSERT_NE(id_at, std::string::npos) << "an <svg> has no id";
    const std::string id = svg.substr(id_at + 5, svg.find('"', id_at + 5) - id_at - 5);
    svgs.insert(id);
    EXPECT_EQ(id.rfind("plot_", 0), 0u) << id;
    EXPECT_GE(std::count(svg.begin(), svg.end(), '<'), 20) << id << " is nearly empty";
    EXPECT_NE(svg.find("<text"), std::string::npos) << id << " has no <text>";
    size_t rects = 0;
    for (size_t r = svg.find("<rect"); r != std::string::npos; r = svg.find("<rect", r + 1)) ++rects;
    EXPECT_GE(rects, 3u) << id << ": background, frame and no mark or bar";
  }
  for (const char* must : {"plot_ssao_error_ms", "plot_passes_modern", "plot_passes_legacy",
                           "plot_shadows_error_ms"})
    EXPECT_TRUE(svgs.count(must)) << "the page lacks the inline <svg id=\"" << must << "\">";
  EXPECT_NE(html.find("<text x=\"360.0\" y=\"28.0\" font-size=\"17\" text-anchor=\"middle\""
                      " dominant-baseline=\"alphabetic\" font-weight=\"bold\">SSAO: RMSE of v"),
            std::string::npos)
      << "the SSAO plot's title is not SVG text";
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().rfind("plot_", 0), 0u)
        << "a plot file beside the page: " << e.path();
  EXPECT_EQ(html.find("src=\"plot_"), std::string::npos);
  EXPECT_EQ(html.find("{{"), std::string::npos) << "a template placeholder left on the page";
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
  plot::ScatterDesc s{"t", "ms", "error", {}};
  s.series.push_back({"a", {{1.0, 0.5}}, {1.0f, 0.0f, 0.0f}});
  s.series.push_back({"b", {{2.0, 1.0}, {3.0, 0.25}}, {0.0f, 0.0f, 1.0f}});
  ASSERT_TRUE(plot::write_scatter_png(s, (dir / "scatter.png").string()).ok());
  plot::BarDesc b{"passes", "ms", {{"depth", 2.0}, {"main", 8.0}}};
  ASSERT_TRUE(plot::write_bar_png(b, (dir / "bars.png").string()).ok());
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
  plot::ScatterDesc empty{"t", "x", "y", {}};
  EXPECT_FALSE(plot::write_scatter_png(empty, (dir / "no.png").string()).ok());
  EXPECT_FALSE(plot::write_bar_png({}, (dir / "no.png").string()).ok());
}

size_t occurrences(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Report, SvgPlotsHaveTheirMarksBarsAndTextLabels) {
  plot::ScatterDesc s{"t <&> \"q\"", "ms", "error", {}};
  s.series.push_back({"a", {{1.0, 0.5}}, {1.0f, 0.0f, 0.0f}});
  s.series.push_back({"b", {{2.0, 1.0}, {3.0, 0.25}}, {0.0f, 0.0f, 1.0f}});
  auto svg = plot::scatter_svg(s, "sc");
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  EXPECT_EQ(svg->rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"sc\"", 0), 0u);
  EXPECT_NE(svg->find("viewBox=\"0 0 720 480\""), std::string::npos);
  EXPECT_NE(svg->find("</svg>"), std::string::npos);
  // Red: a marker and a legend swatch; blue: two markers, the joining line and a swatch.
  EXPECT_EQ(occurrences(*svg, "fill=\"#ff0000\""), 2u);
  EXPECT_EQ(occurrences(*svg, "fill=\"#0000ff\""), 3u);
  EXPECT_EQ(occurrences(*svg, "<polyline"), 1u);
  EXPECT_NE(svg->find("stroke=\"#0000ff\""), std::string::npos);
  // The title (escaped), the axis labels, the legend, the single point's label and the ticks are
  // text, not pixels.
  EXPECT_NE(svg->find(">t &lt;&amp;&gt; &quot;q&quot;</text>"), std::string::npos);
  EXPECT_NE(svg->find(">ms</text>"), std::string::npos);
  EXPECT_NE(svg->find("rotate(-90"), std::string::npos);
  EXPECT_NE(svg->find(">error</text>"), std::string::npos);
  EXPECT_NE(svg->find(">a (1, 0.5)</text>"), std::string::npos);
  EXPECT_NE(svg->find(">b</text>"), std::string::npos);
  EXPECT_NE(svg->find(">0</text>"), std::string::npos);
  EXPECT_EQ(svg->find("NaN"), std::string::npos);
  EXPECT_GE(occurrences(*svg, "<text"), 12u);

  plot::BarDesc b{"passes", "ms", {{"depth", 2.0}, {"main", 8.0}}};
  auto bars = plot::bar_svg(b);
  ASSERT_TRUE(bars.ok()) << bars.error().message;
  EXPECT_NE(bars->find(">2 ms</text>"), std::string::npos);
  EXPECT_NE(bars->find(">8 ms</text>"), std::string::npos);
  EXPECT_NE(bars->find(">depth</text>"), std::string::npos);
  EXPECT_NE(bars->find(">main</text>"), std::string::npos);
  EXPECT_NE(bars->find(">passes</text>"), std::string::npos);
  EXPECT_EQ(occurrences(*bars, "fill=\"#3366cc\""), 1u);  // the palette's first two colours
  EXPECT_EQ(occurrences(*bars, "fill=\"#d97326\""), 1u);

  // Errors are values: no finite point, no bar, a non-finite bar, a size out of range.
  EXPECT_FALSE(plot::scatter_svg(plot::ScatterDesc{"t", "x", "y", {}}).ok());
  plot::ScatterDesc nan_only{"t", "x", "y", {{"n", {{1.0, std::nan("")}}}}};
  EXPECT_FALSE(plot::scatter_svg(nan_only).ok());
  EXPECT_FALSE(plot::bar_svg({}).ok());
  EXPECT_FALSE(plot::bar_svg(plot::BarDesc{"t", "ms", {{"x", std::nan("")}}}).ok());
  plot::BarDesc tiny = b;
  tiny.width = 10;
  EXPECT_FALSE(plot::bar_svg(tiny).ok());
  EXPECT_EQ(plot::xml_escape("a\"b'c<&>"), "a&quot;b&#39;c&lt;&amp;&gt;");
}

}  // namespace
