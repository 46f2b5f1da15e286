// twinlight pattern: the line-integral SSAO sample pattern (core/ssao/ssao_pattern.hpp): a table of each
// sample's point, radius and volume share, the spread, and optionally the JSON and the cell
// picture.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "core/scene_io/image_io.hpp"
#include "core/ssao/ssao_pattern.hpp"
#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"

namespace twinlight::cli {
namespace {

struct PatternOptions {
  int pairs = 3;
  int raster = 512;
  int png_size = 512;
  std::string json;
  std::string png;
};

core::Status write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text << "\n";
  if (!out) return core::bad_input(path + ": cannot write");
  return {};
}

void print_table(const core::SsaoPattern& p) {
  std::printf("sample          x          y    radius     share\n");
  for (size_t k = 0; k < p.points.size(); ++k) {
    const glm::vec2 q = p.points[k];
    std::printf("%6zu %10.6f %10.6f %9.6f %9.6f\n", k, q.x, q.y, std::hypot(q.x, q.y), p.volume[k]);
  }
  std::printf("spread %.6f (max/min share over all %zu samples, centre included; raster %d)\n",
              p.spread, p.points.size(), p.raster);
}

int run_pattern(const PatternOptions& o) {
  auto p = core::make_ssao_pattern(o.pairs, o.raster);
  if (!p) return report(p.error());
  if (!o.png.empty()) {
    auto rgba = core::pattern_picture(*p, o.png_size);
    if (!rgba) return report(rgba.error());
    auto w = core::write_png_rgba8(o.png, o.png_size, o.png_size, *rgba);
    if (!w) return report(w.error());
  }
  if (!o.json.empty()) {
    auto w = write_text(o.json, core::pattern_json(*p));
    if (!w) return report(w.error());
  }
  print_table(*p);
  return 0;
}

}  // namespace

void add_pattern_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<PatternOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pattern", "the SSAO sample pattern: points, volume shares, spread; JSON and a cell picture");
  cmd->add_option("--pairs", o->pairs, "mirrored pairs around the centre sample, 1..8")
      ->capture_default_str();
  cmd->add_option("--raster", o->raster, "brute-force volume raster, 16..4096")
      ->capture_default_str();
  cmd->add_option("--json", o->json, "write the pattern as JSON");
  cmd->add_option("--png", o->png, "write a picture of the cells");
  cmd->add_option("--png-size", o->png_size, "the picture's side in pixels, 16..8192")
      ->capture_default_str();
  cmd->callback([o, exit_code] { *exit_code = run_pattern(*o); });
}

}  // namespace twinlight::cli
