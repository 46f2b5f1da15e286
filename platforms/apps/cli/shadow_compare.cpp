#include "platforms/apps/cli/shadow_compare.hpp"
#include "platforms/apps/cli/bench_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/plan/frame_plan.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "core/shadows/shadow_caster_cache.hpp"
#include "core/reference/shadow_error.hpp"
#include "core/reference/shadow_truth.hpp"
#include "core/reference/stats.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {
namespace {

struct Run {
  int resolution = 0;
  core::ShadowFilter filter = core::ShadowFilter::kRotated;
  core::ShadowCasterCache cache;
  std::map<core::Pass, std::vector<double>> pass_ms;
  double cost_ms = 0;
  core::ShadowError error;  // against shadow_reference: facing the sun, and every covered pixel
};

const char* filter_name(core::ShadowFilter f) {
  return f == core::ShadowFilter::kGrid ? "grid" : "rotated";
}

bool is_shadow_pass(core::Pass p) {
  return p == core::Pass::kShadowMask ||
         (p >= core::Pass::kShadowCascade1 && p <= core::Pass::kShadowCascade8);
}

}  // namespace

int run_shadow_compare(const SessionOptions& so, const ShadowCompareOptions& o) {
  auto opened =
      open_bench_session(so, o.frames, "--shadow-compare: cascades are the modern backend's");
  if (!opened) return report(opened.error());
  const auto* size = &opened->size;
  const core::SsaoMethod* ssao = &opened->ssao;
  core::Scene* scene = &opened->scene;
  platform::Session* session = &opened->session;

  // Each filter at both resolutions: runs[2 f] is 512, runs[2 f + 1] 2048.
  const core::ShadowFilter filters[] = {core::ShadowFilter::kGrid, core::ShadowFilter::kRotated};
  std::vector<Run> runs(4);
  for (int k = 0; k < 4; ++k) {
    runs[k].filter = filters[k / 2];
    runs[k].resolution = k % 2 ? 2048 : 512;
  }
  core::PlanSettings ps;
  ps.width = size->first;
  ps.height = size->second;
  ps.ssao = *ssao;
  core::FrameRequest timed;
  timed.time_passes = true;
  timed.read_color = false;
  const int warmup = 3;
  for (int i = 0; i < warmup + o.frames; ++i) {
    for (Run& r : runs) {  // round-robin: every run sees the same load
      ps.shadows.resolution = r.resolution;
      ps.shadows.filter = r.filter;
      const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps, &r.cache);
      auto frame = session->backend->render(plan, timed);
      if (!frame) return report(frame.error());
      if (i < warmup) continue;
      for (const auto& [name, ms] : frame->pass_ms) r.pass_ms[name].push_back(ms);
    }
  }
  const core::FramePlan ref_plan = core::plan_frame(*scene, scene->camera, ps);
  const core::ShadowReference ref = core::shadow_reference(*scene, ref_plan);
  nlohmann::json j;
  j["backend"] = session->backend->name();
  j["scene"] = so.scene;
  j["size"] = {size->first, size->second};
  j["frames"] = o.frames;
  j["truth"] = "shadow_reference: Embree rays toward the sun, one a pixel";
  for (Run& r : runs) {
    for (const auto& [name, v] : r.pass_ms) {
      if (is_shadow_pass(name)) r.cost_ms += core::median(v);
    }
    ps.shadows.resolution = r.resolution;
    ps.shadows.filter = r.filter;
    const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
    core::FrameRequest aov_req;
    aov_req.aovs = {core::AovId::kShadow, core::AovId::kDepth, core::AovId::kDirect};
    aov_req.read_color = false;
    auto frame = session->backend->render(plan, aov_req);
    if (!frame) return report(frame.error());
    // Measured where it shows, on surfaces facing the sun; every covered pixel kept beside it.
    r.error = core::shadow_error(frame->aovs.at(core::AovId::kShadow),
                                 frame->aovs.at(core::AovId::kDepth),
                                 frame->aovs.at(core::AovId::kDirect), ref);
    nlohmann::json rj;
    rj["cost_ms"] = r.cost_ms;
    for (const auto& [name, v] : r.pass_ms) {
      if (is_shadow_pass(name)) rj["passes"][std::string(core::pass_name(name))] = core::median(v);
    }
    rj["mean_abs_error_pct"] = 100.0 * r.error.lit_facing.mean_abs;
    rj["wrong_pct"] = 100.0 * r.error.lit_facing.wrong_share;
    rj["pixels"] = r.error.lit_facing.pixels;
    rj["over"] = "covered pixels facing the sun (direct > 0)";
    rj["all_covered"] = {{"mean_abs_error_pct", 100.0 * r.error.all.mean_abs},
                         {"wrong_pct", 100.0 * r.error.all.wrong_share},
                         {"pixels", r.error.all.pixels}};
    j["filters"][filter_name(r.filter)][std::to_string(r.resolution)] = rj;
  }
  j["default_filter"] = filter_name(core::ShadowSettings{}.filter);
  j["targets"] = {{"cost_ratio_max", 0.25}, {"error_points_max", 0.5}};
  std::printf(
      "filter   resolution  shadow ms (cascades + mask)  mean |shadow - reference|  wrong side"
      " of 0.5  (surfaces facing the sun; every covered pixel)\n");
  for (const Run& r : runs) {
    std::printf("%-8s %4d x %-4d %12.3f %18.3f %% (%.3f %%) %12.3f %% (%.3f %%)\n",
                filter_name(r.filter), r.resolution, r.resolution, r.cost_ms,
                100.0 * r.error.lit_facing.mean_abs, 100.0 * r.error.all.mean_abs,
                100.0 * r.error.lit_facing.wrong_share, 100.0 * r.error.all.wrong_share);
  }
  for (int f = 0; f < 2; ++f) {
    const Run& lo = runs[2 * f];
    const Run& hi = runs[2 * f + 1];
    const double ratio = hi.cost_ms > 0 ? lo.cost_ms / hi.cost_ms : NAN;
    const double worse = 100.0 * (lo.error.lit_facing.mean_abs - hi.error.lit_facing.mean_abs);
    nlohmann::json& fj = j["filters"][filter_name(lo.filter)];
    fj["cost_ratio_512_over_2048"] = ratio;
    fj["error_512_minus_2048_points"] = worse;
    fj["wrong_512_minus_2048_points"] =
        100.0 * (lo.error.lit_facing.wrong_share - hi.error.lit_facing.wrong_share);
    std::printf(
        "%s: 512 / 2048 cost %.3fx (target <= 0.25x); error 512 - 2048: %+.3f points "
        "(target <= +0.5)\n",
        filter_name(lo.filter), ratio, worse);
  }
  const std::string text = j.dump(2);
  std::printf("%s\n", text.c_str());
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!(f << text << "\n")) return report(core::bad_input(o.json + ": cannot write"));
  }
  return 0;
}

}  // namespace twinlight::cli
