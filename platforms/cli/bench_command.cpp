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

#include "core/ao_truth.hpp"
#include "core/frame_plan.hpp"
#include "core/scene_loader.hpp"
#include "platforms/cli/commands.hpp"
#include "platforms/cli/common.hpp"
#include "platforms/context/session.hpp"

namespace cli {
namespace {

struct BenchOptions : SessionOptions {
  int frames = 120;
  std::string json;
};

struct Stats {
  double median = 0, min = 0, max = 0;
};

Stats stats_of(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int run_bench(const BenchOptions& o) {
  auto size = parse_size(o.size);
  if (!size) return report(size.error());
  if (o.frames < 1 || o.frames > 100000)
    return report(core::bad_input("--frames must be 1..100000"));
  auto ssao = parse_ssao(o.ssao);
  if (!ssao) return report(ssao.error());
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return report(scene.error());
  auto session = platform::open_session({o.backend, o.platform, size->first, size->second});
  if (!session) return report(session.error());
  std::printf("twinlight: backend %s\n", session->reason.c_str());

  core::PlanSettings ps;
  ps.width = size->first;
  ps.height = size->second;
  ps.ssao = *ssao;
  core::FrameRequest req;
  req.time_passes = true;
  std::vector<double> frame_ms, plan_ms;
  std::map<std::string, std::vector<double>> pass_ms;
  const int warmup = 3;
  for (int i = 0; i < warmup + o.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
    const double p = ms_since(t0);
    auto frame = session->backend->render(plan, req);
    if (!frame) return report(frame.error());
    const double f = ms_since(t0);
    if (i < warmup) continue;
    frame_ms.push_back(f);
    plan_ms.push_back(p);
    for (const auto& [name, ms] : frame->pass_ms) pass_ms[name].push_back(ms);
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
  if (*ssao != core::SsaoMethod::kOff) {
    // Error beside cost: one more frame's ao_raw and ao against the ray-cast truth.
    core::FrameRequest aov_req;
    aov_req.aovs = {"ao_raw", "ao", "depth"};
    const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
    auto frame = session->backend->render(plan, aov_req);
    if (!frame) return report(frame.error());
    constexpr int kTruthSamples = 64;
    const core::Aov truth =
        core::ao_truth(*scene, plan, frame->aovs.at("depth"), scene->settings.ssao_radius, kTruthSamples);
    auto rmse = [&](const core::Aov& a) {
      double sum = 0;
      size_t n = 0;
      for (size_t p = 0; p < truth.data.size(); ++p) {
        if (frame->aovs.at("depth").data[p] <= 0.0f) continue;
        sum += std::pow(a.data[p] - truth.data[p], 2);
        ++n;
      }
      return n ? std::sqrt(sum / n) : 0.0;
    };
    j["ssao"] = {{"method", o.ssao},
                 {"rmse_raw", rmse(frame->aovs.at("ao_raw"))},
                 {"rmse", rmse(frame->aovs.at("ao"))},
                 {"truth", "ao_truth, Embree ray parity, " + std::to_string(kTruthSamples) + " Halton points a pixel"}};
  }
  for (const auto& [name, v] : pass_ms) j["passes"][name] = stats_of(v).median;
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
  cmd->callback([o, exit_code] { *exit_code = run_bench(*o); });
}

}  // namespace cli
