// report.hpp: the inside of `twinlight report` (report_command.cpp parses the flags). Three steps:
// collect (render and time both backends, GL), metrics (every figure against its ground truth,
// CPU only, with core::median and core::rmse_covered shared with bench), then the page (the PNG/EXR
// pictures and index.html, from the embedded template page.html, plots inline as SVG).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"
#include "core/base/frame.hpp"
#include "core/base/scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/reference/consistency.hpp"
#include "core/reference/shadow_truth.hpp"

namespace twinlight::cli {

struct ReportOptions {
  std::string scene = "builtin:default";
  std::string out_dir = "report";
  std::string size = "640x480";
  std::string platform = "auto";
  int truth_samples = 256;
  bool allow_outside_files = false;
};

inline constexpr int kTimedFrames = 5;  // median of 5 after one warm-up frame

struct Timed {
  double frame_ms = 0.0;
  std::map<core::Pass, double> pass_ms;  // medians
};

struct BackendRun {
  std::string name, reason;
  core::Frame aov_frame;  // colour + the AOVs
  Timed timed;            // volumes on
  Timed timed_no_volumes;
  Timed timed_no_shadows;
  core::AovSet aovs;
};

// One SSAO method on the modern backend: its frame (ao_raw, ao, depth) and its times.
struct SsaoRun {
  std::string method;
  bool built = false;
  std::string note;  // why not, when not built
  core::Frame frame;
  Timed timed;
};

// Everything the GL side produced.
struct Collected {
  int width = 0, height = 0;
  core::Scene scene;
  core::FramePlan plan;                     // the frame both backends drew
  std::optional<core::FramePlan> ssao_plan;  // the first built SSAO method's plan (for ao_truth)
  std::vector<BackendRun> runs;             // modern, legacy
  std::vector<SsaoRun> ssao;
};

struct SsaoRow {
  std::string method;
  bool built = false;
  std::string note;
  double rmse_raw = 0, rmse = 0, pass_ms = 0;  // RMSE NaN when no pixel is covered
  // The error that reaches the picture: visibility v = clamp(2 (1 - ao), 0, 1) of the filtered ao
  // against v of the truth (core/reference/ssao_error.hpp).
  double rmse_v = 0;
  std::string against;  // ao_truth, or ao_cosine_truth for horizon (its own quantity)
};

struct VolumeRow {
  std::string backend;
  double error = 0, added_ms = 0;  // error NaN when no pixel counts
};

struct ShadowRow {
  std::string backend;
  double error = 0, added_ms = 0;  // error: over surfaces facing the sun; NaN when none counts
  size_t pixels = 0;
  double error_all = 0;  // over every covered pixel, back faces included (raw)
};

// Every figure, each against its truth.
struct Metrics {
  core::ConsistencyReport consistency;
  std::optional<core::Aov> ao_truth;
  std::optional<core::Aov> ao_cosine_truth;  // horizon's own reference (cosine-weighted)
  std::vector<SsaoRow> ssao_rows;
  std::vector<VolumeRow> volume_rows;
  core::ShadowReference shadow_ref;
  std::vector<ShadowRow> shadow_rows;
};

core::Result<Collected> collect(const ReportOptions& o);
Metrics metrics(const ReportOptions& o, const Collected& c);
// The pictures beside the page (PNG, EXR) and index.html.
core::Status write_pictures(const ReportOptions& o, const Collected& c, const Metrics& m);
core::Result<std::string> page(const ReportOptions& o, const Collected& c, const Metrics& m);

// How the AOV named `aov` becomes a PNG, as the page states it (HTML).
std::string mapping_text(const std::string& aov);

// HTML-escapes & < > " '.
std::string html_escape(std::string_view s);
// A number for the page: "n/a" for NaN, "&infin;" for an infinity, else fixed decimals.
std::string num(double v, int decimals = 3);

// The embedded page.html (generated at build time by embed_page.cmake).
std::string_view report_page_template();

}  // namespace twinlight::cli
