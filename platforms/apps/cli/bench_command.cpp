// twinlight bench: frame and per-pass times over N frames, with the CPU plan time. On llvmpipe a
// pass is bracketed by glFinish and the CPU clock (timer queries read ~0 there); on a GPU by
// GL_TIME_ELAPSED. The JSON says which ("timing").
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/base/camera_path.hpp"
#include "core/reference/ao_truth.hpp"
#include "core/reference/ssao_error.hpp"
#include "core/reference/stats.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "core/plan/plan_cache.hpp"
#include "platforms/apps/cli/bench_session.hpp"
#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/apps/cli/shadow_compare.hpp"
#include "platforms/apps/cli/ssao_compare.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {
namespace {

struct BenchOptions : SessionOptions {
  int frames = 120;
  std::string json;
  bool ssao_compare =
      false;         // off, vo, points, horizon in one run (platforms/apps/cli/ssao_compare.hpp)
  std::string plot;  // with --ssao-compare: the error-against-ms PNG
  float ssao_connect = 0.0f;    // with --ssao-compare: core::SsaoPlan::connect for vo
  // ao_truth's points a pixel for the error figures; 0: the mode's default. --ssao-compare, the
  // error tool, takes 256 as `render` does (at 64 the truth's own noise added about 0.01 to vo's
  // RMSE v on builtin:default, docs/ssao.md). The plain bench, whose error is a side figure, takes
  // 64: at 256 the 400-block town's one error frame took 50 s more than its timed frames.
  int truth_samples = 0;
  std::string shadow_filter;     // grid|rotated; empty: core's default
  std::string submission;        // multi-draw|per-draw; empty: core's default
  int shadow_resolution = 0;    // cascade texels a side; 0: the scene's (512 by default)
  bool shadow_compare = false;  // 512 against 2048 cascades (platforms/apps/cli/shadow_compare.hpp)
  std::string occlusion;  // auto|queries|hiz|off; empty: auto
  bool path = false;  // timed frame i of n on the scene's camera_path (core/base/camera_path.hpp)
};

struct Stats {
  double median = 0, min = 0, max = 0;
};

Stats stats_of(std::vector<double> v) {
  if (v.empty()) return {};
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {core::median(v), *lo, *hi};
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int run_bench(const BenchOptions& o) {
  auto opened = open_bench_session(o, o.frames, nullptr, o.path);
  if (!opened) return report(opened.error());
  const auto* size = &opened->size;
  const core::SsaoMethod* ssao = &opened->ssao;
  core::Scene* scene = &opened->scene;
  platform::Session* session = &opened->session;

  core::PlanSettings ps;
  ps.width = size->first;
  ps.height = size->second;
  ps.ssao = *ssao;
  ps.shadows.resolution = o.shadow_resolution;
  auto filter = parse_shadow_filter(o.shadow_filter, session->backend->kind());
  if (!filter) return report(filter.error());
  ps.shadows.filter = *filter;
  auto submission = parse_submission(o.submission, session->backend->kind());
  if (!submission) return report(submission.error());
  ps.submission = *submission;
  ps.target = core::plan_target(session->backend->kind());
  auto occlusion = parse_occlusion(o.occlusion, session->backend->kind(), ps.submission);
  if (!occlusion) return report(occlusion.error());
  ps.occlusion = *occlusion;
  apply_session_plan_options(o, ps);
  core::PlanCache plan_cache;  // the cascades' alternation and what else a running game keeps
  std::vector<std::map<std::string, std::vector<double>>> cascade_counts;
  core::FrameRequest req;
  req.time_passes = true;
  core::Occlusion resolved_occlusion = ps.occlusion;  // the timed plans' choice (kAuto resolved)
  bool one_pass = false;  // the timed plans' FramePlan::legacy_one_pass()
  std::vector<double> frame_ms, plan_ms;
  std::map<core::Pass, std::vector<double>> pass_ms;
  std::map<std::string, std::vector<double>> counters;
  const int warmup = 3;
  // With --path, timed frame i of n is at the path's core::camera_path_frame_time and the warm-up
  // frames at its start; without, every frame is the scene camera's.
  const auto camera_of = [&](int timed) {
    return o.path ? core::camera_on_path(scene->camera_path, scene->camera,
                                         core::camera_path_frame_time(scene->camera_path,
                                                                      std::max(timed, 0), o.frames))
                  : scene->camera;
  };
  for (int i = 0; i < warmup + o.frames; ++i) {
    const core::Camera camera = camera_of(i - warmup);
    const auto t0 = std::chrono::steady_clock::now();
    const core::FramePlan plan = core::plan_frame(*scene, camera, ps, &plan_cache);
    const double p = ms_since(t0);
    resolved_occlusion = plan.occlusion;
    one_pass = plan.legacy_one_pass();
    if (i >= warmup) {
      counters["main_drawn"].push_back(plan.main_culling.drawn);
      counters["main_removed_frustum"].push_back(plan.main_culling.removed_frustum);
      counters["main_removed_contribution"].push_back(plan.main_culling.removed_contribution);
      if (const core::LegacyBatchPlan& lb = plan.legacy_batches; lb.batches) {
        counters["legacy_batches"].push_back(double(lb.batches->batches.size()));
        size_t members = 0;
        for (const core::StaticBatch& b : lb.batches->batches) members += b.objects.size();
        counters["legacy_batched_objects"].push_back(double(members));
        counters["legacy_batches_main"].push_back(double(lb.main.size()));
        // The sun map draws depth batches (core::DepthBatch): how many there are, then how many it drew.
        counters["legacy_depth_batches"].push_back(double(lb.batches->depth_batches.size()));
        counters["legacy_batches_sun_map"].push_back(double(lb.sun_map.size()));
        counters["legacy_sun_map_removed_contribution"].push_back(
            double(lb.sun_map_removed_contribution));
      }
      cascade_counts.resize(plan.shadows.cascades.size());
      for (size_t c = 0; c < plan.shadows.cascades.size(); ++c) {
        const core::ShadowCascadePlan& k = plan.shadows.cascades[c];
        cascade_counts[c]["drawn"].push_back(k.drawn);
        cascade_counts[c]["removed_frustum"].push_back(k.removed_frustum);
        cascade_counts[c]["removed_contribution"].push_back(k.removed_contribution);
        cascade_counts[c]["removed_alternation"].push_back(k.removed_alternation);
      }
    }
    auto frame = session->backend->render(plan, req);
    if (!frame) return report(frame.error());
    const double f = ms_since(t0);
    if (i < warmup) continue;
    frame_ms.push_back(f);
    plan_ms.push_back(p);
    for (const auto& [name, ms] : frame->pass_ms) pass_ms[name].push_back(ms);
    for (const auto& [name, n] : frame->counters) counters[name].push_back(n);
  }
  const Stats fs = stats_of(frame_ms);
  nlohmann::json j;
  j["backend"] = session->backend->name();
  j["context"] = session->reason;
  j["scene"] = o.scene;
  j["triangles"] = scene->triangle_count();
  j["size"] = {size->first, size->second};
  j["frames"] = o.frames;
  j["frame_ms"] = {{"median", fs.median}, {"min", fs.min}, {"max", fs.max}};
  j["fps_median"] = fs.median > 0 ? 1000.0 / fs.median : 0.0;
  j["plan_ms"] = stats_of(plan_ms).median;
  j["timing"] = session->backend->timing_method();
  if (session->backend->kind() != core::BackendKind::kModern) {
    j["legacy_one_pass"] = one_pass;  // what the plan chose; --legacy-one-pass is what was asked
  }
  if (session->backend->kind() != core::BackendKind::kLegacy) {
    j["submission"] = ps.submission == core::Submission::kMultiDraw ? "multi-draw" : "per-draw";
    j["occlusion"] = occlusion_name(resolved_occlusion);
    j["occlusion_asked"] = occlusion_name(ps.occlusion);
  }
  if (o.path) {
    const core::CameraPath& path = scene->camera_path;
    j["camera_path"] = {{"keys", path.keys.size()},
                        {"start_s", path.keys.front().time},
                        {"end_s", path.keys.back().time}};
  } else {
    j["camera_path"] = nullptr;
  }
  // The error frame and the shadow resolution are the first timed frame's view.
  const core::Camera first = camera_of(0);
  const core::FramePlan error_plan = core::plan_frame(*scene, first, ps);
  if (error_plan.ssao.method != core::SsaoMethod::kOff) {  // the legacy path plans none
    // Error beside cost: one more frame's ao_raw and ao against the ray-cast truth, in ao and in
    // the visibility v = clamp(2 (1 - ao), 0, 1) the final colour uses.
    core::FrameRequest aov_req;
    aov_req.aovs = {core::AovId::kAoRaw, core::AovId::kAo, core::AovId::kDepth};
    const core::FramePlan& plan = error_plan;
    auto frame = session->backend->render(plan, aov_req);
    if (!frame) return report(frame.error());
    const int truth_samples = o.truth_samples ? o.truth_samples : 64;
    const core::Aov truth = core::ao_truth(*scene, plan, frame->aovs.at(core::AovId::kDepth),
                                           scene->settings.ssao_radius, truth_samples);
    const core::Aov& depth = frame->aovs.at(core::AovId::kDepth);
    // NaN (no covered pixel) goes out as JSON null.
    const auto rmse = [&](const core::Aov& a) {
      const double v = core::rmse_covered(a, truth, depth);
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    const auto visible = [&](const core::Aov& a) {
      const double v = core::ssao_error(a, truth, depth).rmse_v;
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    };
    j["ssao"] = {{"method", std::string(core::ssao_method_name(*ssao))},
                 {"rmse_raw", rmse(frame->aovs.at(core::AovId::kAoRaw))},
                 {"rmse", rmse(frame->aovs.at(core::AovId::kAo))},
                 {"rmse_v_raw", visible(frame->aovs.at(core::AovId::kAoRaw))},
                 {"rmse_v", visible(frame->aovs.at(core::AovId::kAo))},
                 {"truth", "ao_truth, Embree ray parity, " + std::to_string(truth_samples) +
                               " Halton points a pixel"}};
  }
  for (const auto& [pass, v] : pass_ms) j["passes"][std::string(core::pass_name(pass))] = stats_of(v).median;
  // Main-camera culling (core) and the occlusion queries (modern), medians over the frames.
  for (const auto& [name, v] : counters) j["culling"][name] = stats_of(v).median;
  // Per cascade: generation time and casters, mean over the frames (alternation makes cascades
  // 2 and 3 differ frame to frame); the mask pass's time.
  if (!cascade_counts.empty()) {
    nlohmann::json sj;
    sj["resolution"] = core::plan_frame(*scene, first, ps).shadows.resolution;
    for (size_t c = 0; c < cascade_counts.size(); ++c) {
      nlohmann::json cj;
      const core::Pass pass = core::shadow_cascade_pass(int(c));
      if (pass_ms.count(pass)) cj["ms"] = stats_of(pass_ms[pass]).median;
      for (const auto& [name, v] : cascade_counts[c]) {
        double sum = 0;
        for (double x : v) sum += x;
        cj[name] = v.empty() ? 0.0 : sum / double(v.size());
      }
      sj["cascades"].push_back(cj);
    }
    if (pass_ms.count(core::Pass::kShadowMask)) sj["mask_ms"] = stats_of(pass_ms[core::Pass::kShadowMask]).median;
    j["shadows"] = sj;
  }
  const std::string text = j.dump(2);
  std::printf("%s\n", text.c_str());
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!(f << text << "\n")) return report(core::bad_input(o.json + ": cannot write"));
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "time frames and passes; --json writes the figures");
  add_session_options(cmd, *o);
  cmd->add_option("--frames", o->frames, "timed frames (after 3 warm-up frames)")
      ->capture_default_str();
  cmd->add_option("--json", o->json, "write the figures to FILE");
  cmd->add_flag("--ssao-compare", o->ssao_compare,
                "time off, vo, points and horizon in one run and print their RMSE table");
  cmd->add_option("--plot", o->plot, "with --ssao-compare: write RMSE against ms to FILE.png");
  cmd->add_option("--ssao-connect", o->ssao_connect,
                  "with --ssao-compare: the pair rule's continuity test, in radii (0: off); "
                  "it changes vo_plain, for vo measures every line on the screen")
      ->check(CLI::Range(0.0f, 10.0f));
  cmd->add_option("--truth-samples", o->truth_samples,
                  "ao_truth points a pixel for the SSAO error figures, 1..4096 (default 64; "
                  "256 with --ssao-compare)");
  cmd->add_option("--shadow-resolution", o->shadow_resolution,
                  "cascade shadow map texels a side (16..8192; default: the scene's, 512)");
  add_shadow_filter_option(cmd, o->shadow_filter);
  add_submission_option(cmd, o->submission);
  add_occlusion_option(cmd, o->occlusion);
  cmd->add_flag("--shadow-compare", o->shadow_compare,
                "512x512 against 2048x2048 cascades in one run: cost and error against "
                "shadow_reference");
  cmd->add_flag("--path", o->path,
                "timed frame i of --frames follows the scene's camera_path (a scene file key)");
  cmd->callback([o, exit_code, cmd] {
    if (!std::isfinite(o->ssao_connect)) {  // CLI11's range lets NaN through
      *exit_code = report(core::bad_input("--ssao-connect must be a number in 0..10"));
      return;
    }
    if (!o->ssao_compare && !o->plot.empty()) {
      *exit_code = report(core::bad_input("--plot needs --ssao-compare"));
      return;
    }
    if (cmd->count("--truth-samples") && (o->truth_samples < 1 || o->truth_samples > 4096)) {
      *exit_code = report(core::bad_input("--truth-samples must be 1..4096"));
      return;
    }
    if (o->shadow_resolution != 0 && (o->shadow_resolution < 16 || o->shadow_resolution > 8192)) {
      *exit_code = report(core::bad_input("--shadow-resolution must be 16..8192"));
      return;
    }
    if (o->path && (o->ssao_compare || o->shadow_compare)) {
      *exit_code = report(core::bad_input(
          "--path times the plain bench: not with --ssao-compare or --shadow-compare"));
      return;
    }
    if (o->shadow_compare && !o->shadow_filter.empty()) {
      *exit_code = report(core::bad_input(
          "--shadow-filter: --shadow-compare times both filters, grid and rotated"));
      return;
    }
    if ((o->shadow_compare || o->ssao_compare) && !o->submission.empty()) {
      *exit_code = report(core::bad_input(
          "--submission: --ssao-compare and --shadow-compare time the default submission; "
          "compare submissions with the plain bench"));
      return;
    }
    if ((o->shadow_compare || o->ssao_compare) && !o->occlusion.empty()) {
      *exit_code = report(core::bad_input(
          "--occlusion: --ssao-compare and --shadow-compare time the default culling; "
          "compare culling with the plain bench"));
      return;
    }
    if (o->shadow_compare) {
      *exit_code = run_shadow_compare(*o, ShadowCompareOptions{o->frames, o->json});
      return;
    }
    *exit_code = o->ssao_compare
                     ? run_ssao_compare(
                           *o, SsaoCompareOptions{o->frames, o->truth_samples ? o->truth_samples : 256,
                                              o->json, o->plot, o->ssao_connect})
                     : run_bench(*o);
  });
}

}  // namespace twinlight::cli
