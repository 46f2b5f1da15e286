// report_collect.cpp: the GL side of `twinlight report`: both backends' colour and AOVs, their
// frame and pass times (volumes on and off, shadows on and off), and each SSAO method's frame.
#include <chrono>
#include <cstdio>

#include "core/reference/stats.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/apps/cli/report/report.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {
namespace {

// Median frame and pass times of kTimedFrames colour frames after a warm-up frame.
core::Result<Timed> time_frames(core::Backend& b, const core::FramePlan& plan) {
  core::FrameRequest req;
  req.time_passes = true;
  std::vector<double> frame;
  std::map<core::Pass, std::vector<double>> passes;
  for (int i = 0; i <= kTimedFrames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto f = b.render(plan, req);
    if (!f) return f.error();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i == 0) continue;
    frame.push_back(ms);
    for (const auto& [n, v] : f->pass_ms) passes[n].push_back(v);
  }
  Timed t;
  t.frame_ms = core::median(frame);
  for (auto& [n, v] : passes) t.pass_ms[n] = core::median(v);
  return t;
}

// Each SSAO method the build has, on the modern backend.
SsaoRun ssao_run(core::Backend& b, const core::Scene& scene, const core::PlanSettings& ps,
                 const std::string& method, std::optional<core::FramePlan>* first_plan) {
  SsaoRun run;
  run.method = method;
  auto m = parse_ssao(method);
  if (!m) {
    run.note = m.error().message;
    return run;
  }
  core::PlanSettings pss = ps;
  pss.ssao = *m;
  const core::FramePlan plan = core::plan_frame(scene, scene.camera, pss);
  core::FrameRequest req;
  req.aovs = {core::AovId::kAoRaw, core::AovId::kAo, core::AovId::kDepth};
  auto f = b.render(plan, req);
  auto t = f ? time_frames(b, plan) : core::Result<Timed>(f.error());
  if (!f || !t) {
    run.note = (f ? t.error() : f.error()).message;
    return run;
  }
  run.built = true;
  run.frame = std::move(*f);
  run.timed = *t;
  if (!*first_plan) *first_plan = plan;
  return run;
}

}  // namespace

core::Result<Collected> collect(const ReportOptions& o) {
  auto size = parse_size(o.size);
  if (!size) return size.error();
  if (o.truth_samples < 1 || o.truth_samples > 4096)
    return core::bad_input("--truth-samples must be 1..4096");
  const auto plat = platform::parse_platform_choice(o.platform);
  if (!plat) return core::bad_input("--platform: '" + o.platform + "' is not auto, egl or osmesa");
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return scene.error();
  Collected c;
  c.width = size->first;
  c.height = size->second;
  c.scene = std::move(*scene);

  core::PlanSettings ps;
  ps.width = c.width;
  ps.height = c.height;
  c.plan = core::plan_frame(c.scene, c.scene.camera, ps);
  core::PlanSettings ps_nv = ps;
  ps_nv.volumes = false;
  const core::FramePlan plan_nv = core::plan_frame(c.scene, c.scene.camera, ps_nv);
  core::PlanSettings ps_ns = ps;  // no shadow of any kind: cascades, the legacy map, drop shadow
  ps_ns.shadows.enabled = false;
  ps_ns.legacy_shadow.enabled = false;
  ps_ns.drop_shadow = false;
  const core::FramePlan plan_ns = core::plan_frame(c.scene, c.scene.camera, ps_ns);
  const core::AovSet want = {core::AovId::kAmbient, core::AovId::kDirect, core::AovId::kNormal,
                             core::AovId::kDepth,   core::AovId::kVolume, core::AovId::kShadow};

  for (const auto choice : {platform::BackendChoice::kModern, platform::BackendChoice::kLegacy}) {
    auto session = platform::open_session({choice, *plat, c.width, c.height});
    if (!session) return session.error();
    std::printf("twinlight: report backend %s\n", session->reason.c_str());
    core::Backend& b = *session->backend;
    BackendRun run;
    run.name = std::string(platform::to_string(choice));
    run.reason = session->reason;
    run.aovs = want & b.supported_aovs();
    core::FrameRequest req;
    req.aovs = run.aovs;
    auto f = b.render(c.plan, req);
    if (!f) return f.error();
    run.aov_frame = std::move(*f);
    auto t = time_frames(b, c.plan);
    if (!t) return t.error();
    run.timed = *t;
    if (!c.scene.volumes.empty()) {
      auto tn = time_frames(b, plan_nv);
      if (!tn) return tn.error();
      run.timed_no_volumes = *tn;
    }
    auto ts = time_frames(b, plan_ns);
    if (!ts) return ts.error();
    run.timed_no_shadows = *ts;
    if (choice == platform::BackendChoice::kModern) {  // SSAO is the modern backend's
      for (const std::string method : {"vo", "vo_plain", "points", "horizon"})
        c.ssao.push_back(ssao_run(b, c.scene, ps, method, &c.ssao_plan));
    }
    c.runs.push_back(std::move(run));
  }
  return c;
}

}  // namespace twinlight::cli
