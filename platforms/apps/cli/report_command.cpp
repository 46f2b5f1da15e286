// twinlight report: one self-contained HTML page (index.html, its PNGs beside it) with every
// figure the project measures for a scene: both backends' colour side by side, each AOV both
// produce (EXR beside a PNG made by a stated mapping), the difference images, the consistency
// figures (core/reference/consistency.hpp, the tests' metric), each technique's error against its ground
// truth beside its cost, and plots inline as SVG (error against milliseconds; a bar per pass). A
// script in the page sets document.title to "report ok: N images" once every image has decoded,
// so a headless browser can check the page (tests/platforms/report_test.cpp).
//
// The work is in report/: collect (GL), metrics (CPU, against the truths), then the pictures and
// the page (report/page.html, embedded at build time).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/apps/cli/report/report.hpp"

namespace twinlight::cli {
namespace {

int run_report(const ReportOptions& o) {
  auto c = collect(o);
  if (!c) return report(c.error());
  const Metrics m = metrics(o, *c);
  std::printf("twinlight: report consistency %s\n", m.consistency.summary().c_str());
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return report(core::bad_input(o.out_dir + ": cannot create: " + ec.message()));
  if (auto e = write_pictures(o, *c, m); !e) return report(e.error());
  auto html = page(o, *c, m);
  if (!html) return report(html.error());
  const std::string index = (std::filesystem::path(o.out_dir) / "index.html").string();
  std::ofstream f(index);
  if (!(f << *html)) return report(core::bad_input(index + ": cannot write"));
  std::printf("twinlight: report wrote %s\n", index.c_str());
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "an HTML page of both backends, every AOV, the differences and the figures");
  cmd->add_option("--scene", o->scene, "builtin:NAME, FILE.scene.json, FILE.gltf or FILE.glb")
      ->capture_default_str();
  cmd->add_option("--out-dir", o->out_dir, "folder for index.html and its PNGs")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--platform", o->platform, "auto|egl|osmesa")->capture_default_str();
  cmd->add_option("--truth-samples", o->truth_samples, "ao_truth points a pixel")
      ->capture_default_str();
  add_allow_outside_files(cmd, o->allow_outside_files);
  cmd->callback([o, exit_code] { *exit_code = run_report(*o); });
}

}  // namespace twinlight::cli
