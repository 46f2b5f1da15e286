#include "platforms/cli/ssao_compare.hpp"
#include "platforms/cli/bench_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/ao_cosine_truth.hpp"
#include "core/ao_truth.hpp"
#include "core/frame_plan.hpp"
#include "core/scene_loader.hpp"
#include "platforms/cli/plot_png.hpp"
#include "platforms/context/session.hpp"

namespace cli {
namespace {

struct Method {
  Method(const char* n, core::SsaoMethod m, std::array<float, 3> c)
      : name(n), method(m), color(c) {}
  const char* name;
  core::SsaoMethod method;
  std::array<float, 3> color;
  std::vector<double> frame_ms;
  std::map<std::string, std::vector<double>> pass_ms;
  double rmse_raw = NAN, rmse = NAN;
  std::string against;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double rmse(const core::Aov& a, const core::Aov& truth, const core::Aov& depth) {
  double sum = 0;
  size_t n = 0;
  for (size_t p = 0; p < truth.data.size(); ++p) {
    if (depth.data[p] <= 0.0f) continue;
    sum += std::pow(double(a.data[p]) - truth.data[p], 2);
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : NAN;
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

int run_ssao_compare(const SessionOptions& so, const SsaoCompareOptions& o) {
  auto opened = open_bench_session(
      so, o.frames, "--ssao-compare: SSAO is the modern backend's (--backend modern)");
  if (!opened) return report(opened.error());
  const auto* size = &opened->size;
  core::Scene* scene = &opened->scene;
  platform::Session* session = &opened->session;

  std::vector<Method> methods = {{"off", core::SsaoMethod::kOff, {0.5f, 0.5f, 0.5f}},
                                 {"vo", core::SsaoMethod::kVolumetric, {0.85f, 0.2f, 0.15f}},
                                 {"points", core::SsaoMethod::kPoints, {0.2f, 0.4f, 0.85f}},
                                 {"horizon", core::SsaoMethod::kHorizon, {0.15f, 0.6f, 0.2f}}};
  core::PlanSettings ps;
  ps.width = size->first;
  ps.height = size->second;
  core::FrameRequest timed;
  timed.time_passes = true;
  const int warmup = 3;
  for (int i = 0; i < warmup + o.frames; ++i) {
    for (Method& m : methods) {  // round-robin: load spikes fall on every method alike
      ps.ssao = m.method;
      const auto t0 = std::chrono::steady_clock::now();
      core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
      plan.ssao.connect = o.connect;
      auto frame = session->backend->render(plan, timed);
      if (!frame) return report(frame.error());
      if (i < warmup) continue;
      m.frame_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      for (const auto& [name, ms] : frame->pass_ms) m.pass_ms[name].push_back(ms);
    }
  }

  // Error: one untimed frame each; the depth buffer is the same for all, so are the references.
  const float radius = scene->settings.ssao_radius;
  core::Aov depth, truth, cosine_truth;
  for (Method& m : methods) {
    if (m.method == core::SsaoMethod::kOff) continue;
    ps.ssao = m.method;
    core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
    plan.ssao.connect = o.connect;
    core::FrameRequest req;
    req.aovs = {"ao_raw", "ao", "depth"};
    auto frame = session->backend->render(plan, req);
    if (!frame) return report(frame.error());
    if (depth.data.empty()) {
      depth = frame->aovs.at("depth");
      const auto t0 = std::chrono::steady_clock::now();
      truth = core::ao_truth(*scene, plan, depth, radius, o.truth_samples);
      cosine_truth = core::ao_cosine_truth(*scene, plan, depth, radius, o.truth_samples);
      std::printf("references: %d samples a pixel, %.1f s\n", o.truth_samples,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const core::Aov& ref = m.method == core::SsaoMethod::kHorizon ? cosine_truth : truth;
    m.against = m.method == core::SsaoMethod::kHorizon ? "ao_cosine_truth" : "ao_truth";
    m.rmse_raw = rmse(frame->aovs.at("ao_raw"), ref, depth);
    m.rmse = rmse(frame->aovs.at("ao"), ref, depth);
  }

  std::printf("\nscene %s, %dx%d, %d frames a method (medians; timing %s)\n", so.scene.c_str(),
              size->first, size->second, o.frames, session->backend->timing_method().c_str());
  std::printf("%-8s %8s %13s %9s %10s %10s  %s\n", "method", "ssao ms", "bilateral ms", "frame ms",
              "RMSE raw", "RMSE ao", "against");
  nlohmann::json rows = nlohmann::json::array();
  for (const Method& m : methods) {
    const double ssao =
                     median(m.pass_ms.count("ssao") ? m.pass_ms.at("ssao") : std::vector<double>{}),
                 bil = median(m.pass_ms.count("bilateral") ? m.pass_ms.at("bilateral")
                                                           : std::vector<double>{}),
                 frame = median(m.frame_ms);
    if (m.method == core::SsaoMethod::kOff) {
      std::printf("%-8s %8s %13s %9.2f %10s %10s  %s\n", m.name, "-", "-", frame, "-", "-",
                  "(baseline)");
    } else {
      std::printf(
          "%-8s %8.2f %13.2f %9.2f %10.4f %10.4f  %s%s\n", m.name, ssao, bil, frame, m.rmse_raw,
          m.rmse, m.against.c_str(),
          m.method == core::SsaoMethod::kHorizon ? " (cosine-weighted, its own quantity)" : "");
    }
    rows.push_back({{"method", m.name},
                    {"ssao_ms", number(ssao)},
                    {"bilateral_ms", number(bil)},
                    {"frame_ms", number(frame)},
                    {"rmse_raw", number(m.rmse_raw)},
                    {"rmse", number(m.rmse)},
                    {"against", m.against}});
  }
  const auto& vo = rows[1];
  const auto& pts = rows[2];
  const double time_ratio = vo["ssao_ms"].get<double>() / pts["ssao_ms"].get<double>(),
               error_ratio = vo["rmse"].get<double>() / pts["rmse"].get<double>();
  std::printf("vo / points: ssao pass %.2fx (target <= 0.6x), RMSE ao %.2fx (target <= 0.5x)\n",
              time_ratio, error_ratio);

  nlohmann::json j;
  j["backend"] = session->backend->name();
  j["context"] = session->reason;
  j["scene"] = so.scene;
  j["triangles"] = scene->triangle_count();
  j["size"] = {size->first, size->second};
  j["frames"] = o.frames;
  j["timing"] = session->backend->timing_method();
  j["radius"] = radius;
  j["connect"] = o.connect;
  j["references"] = {
      {"ao_truth", "volumetric obscurance, Embree ray parity, " + std::to_string(o.truth_samples) +
                       " Halton points in the ball a pixel"},
      {"ao_cosine_truth",
       "1 - v/2, v the share of " + std::to_string(o.truth_samples) +
           " cosine-weighted rays from the camera ray's hit unblocked within R"}};
  j["methods"] = rows;
  j["vo_over_points"] = {{"ssao_ms", number(time_ratio)}, {"rmse", number(error_ratio)}};
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!(f << j.dump(2) << "\n")) return report(core::bad_input(o.json + ": cannot write"));
  }
  if (!o.plot.empty()) {
    platform::plot::ScatterDesc plot;
    plot.title = "SSAO on " + so.scene + " (" + so.size + "): error against time";
    plot.x_label = "pass ms (raw: ssao; filtered: ssao + bilateral)";
    plot.y_label = "RMSE (raw, then filtered)";
    for (const Method& m : methods) {
      if (m.method == core::SsaoMethod::kOff) continue;
      const double ssao = median(m.pass_ms.at("ssao")), bil = median(m.pass_ms.at("bilateral"));
      plot.series.push_back({std::string(m.name) + " vs " + m.against,
                             {{ssao, m.rmse_raw}, {ssao + bil, m.rmse}},
                             m.color});
    }
    auto written = platform::plot::write_scatter_png(plot, o.plot);
    if (!written) return report(written.error());
  }
  return 0;
}

}  // namespace cli
