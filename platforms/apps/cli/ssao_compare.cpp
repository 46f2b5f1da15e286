#include "platforms/apps/cli/ssao_compare.hpp"
#include "platforms/apps/cli/bench_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "core/reference/ao_cosine_truth.hpp"
#include "core/reference/ao_truth.hpp"
#include "core/reference/ssao_error.hpp"
#include "core/reference/stats.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/apps/plot/plot_png.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {
namespace {

struct Method {
  Method(const char* n, core::SsaoMethod m, std::array<float, 3> c)
      : name(n), method(m), color(c) {}
  const char* name;
  core::SsaoMethod method;
  std::array<float, 3> color;
  std::vector<double> frame_ms;
  std::map<core::Pass, std::vector<double>> pass_ms;
  double rmse_raw = NAN, rmse = NAN;
  core::SsaoErrorSplit split{};  // filtered ao: total, sampling (vs its dense limit), bias
  std::string against, dense;
};

// The method's dense limit over the same depth buffer: the in-shader ao_reference for the line
// integrals; for the rivals, which have none, the mean of their raw estimate over 16 turns of the
// rotation tile (what rotating the samples converges to).
core::Result<core::Aov> dense_limit(core::Backend& b, core::FramePlan plan, std::string* label) {
  core::FrameRequest req;
  if (plan.ssao.reference) {
    req.aovs = {core::AovId::kAoReference};
    auto f = b.render(plan, req);
    if (!f) return f.error();
    *label = "ao_reference (" + std::to_string(plan.ssao.reference_grid) + "^2 lines)";
    return f->aovs.at(core::AovId::kAoReference);
  }
  constexpr int kTurns = 16;
  req.aovs = {core::AovId::kAoRaw};
  const std::vector<float> tile = plan.ssao.tile_angles;
  core::Aov mean;
  for (int k = 0; k < kTurns; ++k) {
    for (size_t i = 0; i < tile.size(); ++i)
      plan.ssao.tile_angles[i] = std::fmod(tile[i] + float(k) * float(M_PI) / kTurns, float(M_PI));
    auto f = b.render(plan, req);
    if (!f) return f.error();
    const core::Aov& a = f->aovs.at(core::AovId::kAoRaw);
    if (k == 0) mean = core::Aov{a.channels, std::vector<float>(a.data.size(), 0.0f)};
    for (size_t i = 0; i < a.data.size(); ++i) mean.data[i] += a.data[i] / kTurns;
  }
  *label = "mean of ao_raw over 16 tile turns";
  return mean;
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
                                 {"vo_plain", core::SsaoMethod::kVolumetricPlain, {0.9f, 0.6f, 0.1f}},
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
    ps.ssao_reference = m.method == core::SsaoMethod::kVolumetric ||
                        m.method == core::SsaoMethod::kVolumetricPlain;
    core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
    plan.ssao.connect = o.connect;
    core::FrameRequest req;
    req.aovs = {core::AovId::kAoRaw, core::AovId::kAo, core::AovId::kDepth};
    auto frame = session->backend->render(plan, req);
    if (!frame) return report(frame.error());
    if (depth.data.empty()) {
      depth = frame->aovs.at(core::AovId::kDepth);
      const auto t0 = std::chrono::steady_clock::now();
      truth = core::ao_truth(*scene, plan, depth, radius, o.truth_samples);
      cosine_truth = core::ao_cosine_truth(*scene, plan, depth, radius, o.truth_samples);
      std::printf("references: %d samples a pixel, %.1f s\n", o.truth_samples,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const core::Aov& ref = m.method == core::SsaoMethod::kHorizon ? cosine_truth : truth;
    m.against = m.method == core::SsaoMethod::kHorizon ? "ao_cosine_truth" : "ao_truth";
    m.rmse_raw = core::rmse_covered(frame->aovs.at(core::AovId::kAoRaw), ref, depth);
    m.rmse = core::rmse_covered(frame->aovs.at(core::AovId::kAo), ref, depth);
    auto dense = dense_limit(*session->backend, plan, &m.dense);
    if (!dense) return report(dense.error());
    m.split = core::ssao_error_split(frame->aovs.at(core::AovId::kAo), *dense, ref, depth);
  }
  ps.ssao_reference = false;

  std::printf("\nscene %s, %dx%d, %d frames a method (medians; timing %s)\n", so.scene.c_str(),
              size->first, size->second, o.frames, session->backend->timing_method().c_str());
  std::printf("%-8s %8s %13s %9s %10s %10s  %s\n", "method", "ssao ms", "bilateral ms", "frame ms",
              "RMSE raw", "RMSE ao", "against");
  nlohmann::json rows = nlohmann::json::array();
  for (const Method& m : methods) {
    const double ssao =
                     core::median(m.pass_ms.count(core::Pass::kSsao) ? m.pass_ms.at(core::Pass::kSsao) : std::vector<double>{}),
                 bil = core::median(m.pass_ms.count(core::Pass::kBilateral) ? m.pass_ms.at(core::Pass::kBilateral)
                                                           : std::vector<double>{}),
                 frame = core::median(m.frame_ms);
    if (m.method == core::SsaoMethod::kOff) {
      std::printf("%-8s %8s %13s %9.2f %10s %10s  %s\n", m.name, "-", "-", frame, "-", "-",
                  "(baseline)");
    } else {
      std::printf(
          "%-8s %8.2f %13.2f %9.2f %10.4f %10.4f  %s%s\n", m.name, ssao, bil, frame, m.rmse_raw,
          m.rmse, m.against.c_str(),
          m.method == core::SsaoMethod::kHorizon ? " (cosine-weighted, its own quantity)" : "");
    }
    const auto split_json = [](const core::SsaoError& e) {
      return nlohmann::json{{"ao", number(e.rmse_ao)}, {"v", number(e.rmse_v)}};
    };
    rows.push_back({{"method", m.name},
                    {"ssao_ms", number(ssao)},
                    {"bilateral_ms", number(bil)},
                    {"frame_ms", number(frame)},
                    {"rmse_raw", number(m.rmse_raw)},
                    {"rmse", number(m.rmse)},
                    {"rmse_v", number(m.split.total.rmse_v)},
                    {"sampling", split_json(m.split.sampling)},
                    {"bias", split_json(m.split.bias)},
                    {"dense_limit", m.dense},
                    {"against", m.against}});
  }
  // Where the error reaches the picture: visibility v = clamp(2 (1 - ao), 0, 1) of the filtered
  // ao against v of the truth, and its split into sampling and bias.
  std::printf("\nerror in v (the picture's visibility) and in ao, filtered, against the truth:\n");
  std::printf("%-8s %9s %9s %11s %11s %9s %9s  %s\n", "method", "RMSE v", "RMSE ao", "sampling v",
              "sampling ao", "bias v", "bias ao", "dense limit");
  for (const Method& m : methods) {
    if (m.method == core::SsaoMethod::kOff) continue;
    const core::SsaoErrorSplit& s = m.split;
    std::printf("%-8s %9.4f %9.4f %11.4f %11.4f %9.4f %9.4f  %s\n", m.name, s.total.rmse_v,
                s.total.rmse_ao, s.sampling.rmse_v, s.sampling.rmse_ao, s.bias.rmse_v, s.bias.rmse_ao,
                m.dense.c_str());
  }
  const auto& vo = rows[1];
  const auto& pts = rows[3];
  const double time_ratio = vo["ssao_ms"].get<double>() / pts["ssao_ms"].get<double>(),
               error_ratio = vo["rmse"].get<double>() / pts["rmse"].get<double>(),
               error_ratio_v = vo["rmse_v"].get<double>() / pts["rmse_v"].get<double>();
  std::printf(
      "vo / points: ssao pass %.2fx (target <= 0.6x), RMSE v %.2fx and RMSE ao %.2fx (target <= "
      "0.5x)\n",
      time_ratio, error_ratio_v, error_ratio);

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
  j["vo_over_points"] = {
      {"ssao_ms", number(time_ratio)}, {"rmse", number(error_ratio)}, {"rmse_v", number(error_ratio_v)}};
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!(f << j.dump(2) << "\n")) return report(core::bad_input(o.json + ": cannot write"));
  }
  if (!o.plot.empty()) {
    plot::ScatterDesc plot;
    plot.title = "SSAO on " + so.scene + " (" + so.size + "): error against time";
    plot.x_label = "pass ms (raw: ssao; filtered: ssao + bilateral)";
    plot.y_label = "RMSE (raw, then filtered)";
    for (const Method& m : methods) {
      if (m.method == core::SsaoMethod::kOff) continue;
      const double ssao = core::median(m.pass_ms.at(core::Pass::kSsao)), bil = core::median(m.pass_ms.at(core::Pass::kBilateral));
      plot.series.push_back({std::string(m.name) + " vs " + m.against,
                             {{ssao, m.rmse_raw}, {ssao + bil, m.rmse}},
                             m.color});
    }
    auto written = plot::write_scatter_png(plot, o.plot);
    if (!written) return report(written.error());
  }
  return 0;
}

}  // namespace twinlight::cli
