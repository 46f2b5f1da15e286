#include "core/plan/null_backend.hpp"

#include <string>

namespace twinlight::core {

AovSet NullBackend::supported_aovs() const {
  return AovSet::all().remove(AovId::kAoTruth).remove(AovId::kShadowReference);
}

Result<Frame> NullBackend::render(const FramePlan& plan, const FrameRequest& request) {
  if (plan.width < 1 || plan.height < 1)
    return bad_input("null backend: a plan of " + std::to_string(plan.width) + "x" +
                     std::to_string(plan.height) + " pixels");
  for (AovId id : (request.aovs - supported_aovs()).ids())
    return bad_input("null backend: AOV '" + std::string(aov_name(id)) + "' is no backend's");
  if (plan.target != PlanTarget::kLegacy && plan.occlusion == Occlusion::kHiZ &&
      plan.submission != Submission::kMultiDraw)
    return bad_input("null backend: Hi-Z culling writes multi-draw commands; the plan submits "
                     "per draw (as the modern backend says)");
  for (AovId id : request.aovs.ids()) {
    const bool needs_ssao = is_ao(id) && plan.ssao.method == SsaoMethod::kOff;
    if (needs_ssao || (id == AovId::kAoReference && !plan.ssao.reference))
      return bad_input("null backend: AOV '" + std::string(aov_name(id)) +
                       "' needs SSAO in the plan" + (needs_ssao ? "" : " with its reference"));
    const bool shadow = id == AovId::kShadow || id == AovId::kShadowRaw;
    if (shadow && !plan.shadows.enabled && !plan.legacy_shadow.enabled)
      return bad_input("null backend: AOV 'shadow' needs shadows in the plan");
  }

  NullFrameRecord r;
  r.width = plan.width;
  r.height = plan.height;
  r.aovs = request.aovs;
  for (const DrawItem& d : plan.draws) {
    r.main_draws += d.main_visible ? 1 : 0;
    const bool tested = d.main_visible && d.query;
    r.occlusion_queries += plan.occlusion == Occlusion::kQueries && tested ? 1 : 0;
    r.hiz_tested += plan.occlusion == Occlusion::kHiZ && tested ? 1 : 0;
  }
  if (plan.shadows.enabled)
    for (const ShadowCascadePlan& c : plan.shadows.cascades)
      r.cascade_draws.push_back(int(c.casters.size()));
  r.volumes = int(plan.volumes.size());
  r.ssao = plan.ssao.method != SsaoMethod::kOff;
  r.drop_shadow = plan.drop_shadow.enabled;
  r.legacy_sun_map = plan.legacy_shadow.enabled;
  frames_.push_back(r);

  Frame f;
  f.width = plan.width;
  f.height = plan.height;
  const size_t n = size_t(f.width) * size_t(f.height);
  if (request.read_color) f.color.assign(n * 4, 0);
  for (size_t p = 0; p < n && request.read_color; ++p) f.color[4 * p + 3] = 255;
  for (AovId id : request.aovs.ids()) {
    // The background's values: nothing covers any pixel, so nothing is shadowed or occluded.
    const bool one = id == AovId::kShadow || id == AovId::kShadowRaw;
    Aov a;
    a.channels = aov_channels(id);
    a.data.assign(n * size_t(a.channels), one ? 1.0f : 0.0f);
    f.aovs[id] = std::move(a);
  }
  f.counters["main_draws"] = r.main_draws;
  if (plan.occlusion == Occlusion::kQueries) f.counters["occlusion_queries"] = r.occlusion_queries;
  if (plan.occlusion == Occlusion::kHiZ) f.counters["hiz_tested"] = r.hiz_tested;
  if (request.time_passes) {
    // Zero for every pass the plan would run: bench and report see the passes' names.
    f.pass_ms[Pass::kMain] = 0.0;
    f.pass_ms[Pass::kReadback] = 0.0;
    if (plan.target != PlanTarget::kLegacy) f.pass_ms[Pass::kDepth] = 0.0;
    if (r.ssao) f.pass_ms[Pass::kSsao] = f.pass_ms[Pass::kBilateral] = 0.0;
    for (size_t c = 0; c < r.cascade_draws.size(); ++c) f.pass_ms[shadow_cascade_pass(int(c))] = 0.0;
    if (plan.shadows.enabled) f.pass_ms[Pass::kShadowMask] = 0.0;
    if (r.legacy_sun_map) f.pass_ms[Pass::kSunMap] = 0.0;
    if (r.drop_shadow) f.pass_ms[Pass::kDropShadow] = 0.0;
  }
  return f;
}

std::unique_ptr<Backend> create_null_backend() { return std::make_unique<NullBackend>(); }

}  // namespace twinlight::core
