// report_metrics.cpp: the figures of `twinlight report`, each against its ground truth: the
// backends' consistency, SSAO against ao_truth (core::rmse_covered, as bench), the volume AOV
// against core::volumes_blend, the shadow AOV against rays toward the sun. CPU only.
#include <cmath>
#include <limits>

#include "core/reference/ao_cosine_truth.hpp"
#include "core/reference/ao_truth.hpp"
#include "core/reference/shadow_error.hpp"
#include "core/reference/ssao_error.hpp"
#include "core/reference/stats.hpp"
#include "core/sh/volume.hpp"
#include "platforms/apps/cli/report/report.hpp"

namespace twinlight::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Pixel-centre world positions from linear depth, then core::volumes_blend: the closed form the
// volume tests use. -1 where nothing was hit.
std::vector<float> volume_truth(const core::Scene& s, const core::FramePlan& plan,
                                const core::Aov& depth, int w, int h) {
  std::vector<float> out(depth.data.size(), -1.0f);
  const glm::mat4 inv_view = glm::inverse(plan.view);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float z = depth.data[static_cast<size_t>(y) * w + x];
      if (z <= 0.0f) continue;
      const glm::vec4 v =
          plan.inverse_projection * glm::vec4((x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2, 1, 1);
      const glm::vec3 dir = glm::vec3(v) / v.w;
      const glm::vec3 p_view = dir * (z / -dir.z);
      out[static_cast<size_t>(y) * w + x] =
          core::volumes_blend(s.volumes, glm::vec3(inv_view * glm::vec4(p_view, 1)));
    }
  }
  return out;
}

// Mean |rendered - truth| where the truth is defined and either is above 0 (as volumes_test);
// NaN when no pixel counts.
double mean_abs(const core::Aov& rendered, const std::vector<float>& truth) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t p = 0; p < truth.size(); ++p) {
    if (truth[p] < 0.0f || (truth[p] == 0.0f && rendered.data[p] == 0.0f)) continue;
    sum += std::abs(rendered.data[p] - truth[p]);
    ++n;
  }
  return n ? sum / n : kNaN;
}

std::vector<SsaoRow> ssao_rows(const Collected& c, const core::Aov* volumetric,
                               const core::Aov* cosine) {
  std::vector<SsaoRow> rows;
  for (const SsaoRun& r : c.ssao) {
    SsaoRow row{r.method, r.built, r.note, kNaN, kNaN, 0.0, kNaN, "ao_truth"};
    const bool horizon = r.method == "horizon";
    const core::Aov* truth = horizon ? cosine : volumetric;
    if (horizon) row.against = "ao_cosine_truth";
    if (r.built && truth) {
      const core::Aov& depth = r.frame.aovs.at(core::AovId::kDepth);
      row.rmse_raw = core::rmse_covered(r.frame.aovs.at(core::AovId::kAoRaw), *truth, depth);
      row.rmse = core::rmse_covered(r.frame.aovs.at(core::AovId::kAo), *truth, depth);
      row.rmse_v = core::ssao_error(r.frame.aovs.at(core::AovId::kAo), *truth, depth).rmse_v;
      for (const auto& [pass, ms] : r.timed.pass_ms) {
        if (pass == core::Pass::kSsao || pass == core::Pass::kBilateral) row.pass_ms += ms;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

// The shadow AOV against shadow_reference over pixels where the backend and the rays hit a
// surface at the same depth (0.5%): on surfaces facing the sun, and over all of them (raw).
ShadowRow shadow_row(const BackendRun& r, const core::ShadowReference& sref) {
  const auto& a = r.aov_frame.aovs;
  const core::ShadowError e = core::shadow_error(
      a.at(core::AovId::kShadow), a.at(core::AovId::kDepth), a.at(core::AovId::kDirect), sref);
  ShadowRow row{r.name, e.lit_facing.mean_abs, r.timed.frame_ms - r.timed_no_shadows.frame_ms,
                e.lit_facing.pixels};
  row.error_all = e.all.mean_abs;
  return row;
}

}  // namespace

Metrics metrics(const ReportOptions& o, const Collected& c) {
  Metrics m;
  const BackendRun& mod = c.runs[0];
  const BackendRun& leg = c.runs[1];
  m.consistency = core::compare_backends(mod.aov_frame, leg.aov_frame);
  for (const SsaoRun& r : c.ssao) {
    if (!r.built || !c.ssao_plan) continue;
    m.ao_truth = core::ao_truth(c.scene, *c.ssao_plan, r.frame.aovs.at(core::AovId::kDepth),
                                c.scene.settings.ssao_radius, o.truth_samples);
    m.ao_cosine_truth =
        core::ao_cosine_truth(c.scene, *c.ssao_plan, r.frame.aovs.at(core::AovId::kDepth),
                              c.scene.settings.ssao_radius, o.truth_samples);
    break;
  }
  m.ssao_rows = ssao_rows(c, m.ao_truth ? &*m.ao_truth : nullptr,
                          m.ao_cosine_truth ? &*m.ao_cosine_truth : nullptr);
  const auto has = [](const BackendRun& r, core::AovId id) { return r.aov_frame.aovs.count(id) > 0; };
  if (!c.scene.volumes.empty() && has(mod, core::AovId::kDepth)) {
    for (const BackendRun& r : c.runs) {
      if (!has(r, core::AovId::kVolume) || !has(r, core::AovId::kDepth)) continue;
      const std::vector<float> vt =
          volume_truth(c.scene, c.plan, r.aov_frame.aovs.at(core::AovId::kDepth), c.width, c.height);
      m.volume_rows.push_back({r.name, mean_abs(r.aov_frame.aovs.at(core::AovId::kVolume), vt),
                               r.timed.frame_ms - r.timed_no_volumes.frame_ms});
    }
  }
  m.shadow_ref = core::shadow_reference(c.scene, c.plan);
  for (const BackendRun& r : c.runs) {
    if (has(r, core::AovId::kShadow) && has(r, core::AovId::kDepth) &&
        has(r, core::AovId::kDirect))
      m.shadow_rows.push_back(shadow_row(r, m.shadow_ref));
  }
  return m;
}

}  // namespace twinlight::cli
