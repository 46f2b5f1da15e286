// The two backends' `shadow` AOVs (modern: cascades, 4x4 PCF, bilateral filter, drop shadow;
// legacy: one fixed-function map, hardware compare, projected drop shadow) agree on builtin:default
// away from shadow edges, both thresholded at 0.5 (docs/shadows.md's figure); each is also
// measured against the ray-cast shadow_reference (which has no drop shadow: compared with the
// drop shadow off).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/reference/consistency.hpp"

#include "core/reference/shadow_truth.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 640, kH = 480;

core::FramePlan plan_with(bool drop) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.drop_shadow = drop;
  return core::plan_frame(default_scene(), default_scene().camera, ps);
}

struct Shadows {
  core::Frame with_drop, world_only;
};

Shadows render(const std::string& backend, const std::string& platform) {
  platform::Session s = open_or_fail(backend, platform, kW, kH);
  Shadows r;
  r.with_drop = render_or_fail(s, plan_with(true), {"shadow", "depth"});
  r.world_only = render_or_fail(s, plan_with(false), {"shadow", "depth"});
  return r;
}

core::ShadowAgreement agree(const core::Frame& a, const core::Frame& b) {
  return core::shadow_agreement(a.aovs.at(core::AovId::kShadow), a.aovs.at(core::AovId::kDepth), b.aovs.at(core::AovId::kShadow),
                                b.aovs.at(core::AovId::kDepth), kW, kH, 3);
}

TEST(ShadowAgree, legacy_and_modern_shadow_agree_on_95_percent_away_from_edges) {
  const Shadows m = render("modern", "egl");
  const Shadows l = render("legacy", "osmesa");
  ASSERT_EQ(m.with_drop.aovs.count(core::AovId::kShadow), 1u);
  ASSERT_EQ(l.with_drop.aovs.count(core::AovId::kShadow), 1u);
  const core::ShadowAgreement both = agree(m.with_drop, l.with_drop);
  const core::ShadowAgreement world = agree(m.world_only, l.world_only);
  const core::ShadowReference ref = core::shadow_reference(default_scene(), plan_with(false));
  const core::Frame truth{kW, kH, {}, {{core::AovId::kShadow, ref.visibility}, {core::AovId::kDepth, ref.depth}}, {}, {}};
  const core::ShadowAgreement mr = agree(m.world_only, truth);
  const core::ShadowAgreement lr = agree(l.world_only, truth);
  std::printf(
      "builtin:default %dx%d, shadow thresholded at 0.5, > 3 px from an edge:\n"
      "  legacy vs modern: %.3f %% of %zu px agree (%zu disagree; %zu px near an edge); world "
      "shadow "
      "alone %.3f %%\n"
      "  vs shadow_reference (world shadow): modern %.3f %%, legacy %.3f %% of %zu / %zu px\n",
      kW, kH, 100.0 * both.share(), both.pixels, both.pixels - both.agree, both.near_edge,
      100.0 * world.share(), 100.0 * mr.share(), 100.0 * lr.share(), mr.pixels, lr.pixels);
  std::printf("  compared px in shadow (legacy): %zu; reference: %zu\n", both.shadowed_b,
              lr.shadowed_b);
  EXPECT_GT(both.pixels, 150000u);
  EXPECT_GT(both.shadowed_b, 10000u);
  EXPECT_GE(both.share(), 0.95);
}

// The legacy map's PCF taps (core::LegacyShadowSettings::pcf_taps): one 2x2 hardware compare
// against the default two and four, offset a texel each way and averaged by the combiners.
// Measured where they act, the band where modern's filtered shadow is neither 0 nor 1, and where
// it reaches the picture, the share of colour pixels off by more than 5/255 (Filament's terms).
TEST(ShadowAgree, legacy_pcf_taps_bring_shadow_edges_toward_modern) {
  auto plan_taps = [](int taps) {
    core::PlanSettings ps;
    ps.width = kW;
    ps.height = kH;
    if (taps > 0) ps.legacy_shadow.pcf_taps = taps;
    return core::plan_frame(default_scene(), default_scene().camera, ps);
  };
  core::Frame m;
  {
    platform::Session s = open_or_fail("modern", "egl", kW, kH);
    m = render_or_fail(s, plan_taps(0), {"shadow", "depth"});
  }
  const std::vector<float>& ms = m.aovs.at(core::AovId::kShadow).data;
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  struct Figure {
    double band_error = 0.0, golden = 0.0;
    size_t band = 0;
  };
  auto measure = [&](int taps) {
    const core::Frame l = render_or_fail(s, plan_taps(taps), {"shadow", "depth"});
    const std::vector<float>& ls = l.aovs.at(core::AovId::kShadow).data;
    Figure f;
    for (size_t p = 0; p < ms.size(); ++p) {
      if (ms[p] <= 0.02f || ms[p] >= 0.98f) continue;
      f.band_error += std::abs(ms[p] - ls[p]);
      ++f.band;
    }
    f.band_error /= double(std::max<size_t>(f.band, 1));
    f.golden = core::share_differing(m.color, l.color, 5);
    return f;
  };
  const Figure one = measure(1), two = measure(2), four = measure(4);
  std::printf(
      "legacy PCF, builtin:default %dx%d, against modern: mean |shadow| over modern's penumbra "
      "(%zu px) 1 tap %.4f, 2 taps %.4f, 4 taps %.4f; colour px over 5/255: %.3f %%, %.3f %%, "
      "%.3f %%\n",
      kW, kH, two.band, one.band_error, two.band_error, four.band_error, 100.0 * one.golden,
      100.0 * two.golden, 100.0 * four.golden);
  EXPECT_GT(two.band, 2000u);
  EXPECT_LT(two.band_error, 0.95 * one.band_error);
  EXPECT_LT(four.band_error, 0.85 * one.band_error);
  EXPECT_LT(two.golden, one.golden);
  EXPECT_LT(four.golden, two.golden);
}

}  // namespace
