// The town's shadows, measured where they show: modern against legacy against shadow_reference
// on the surfaces that face the sun (direct > 0). A back face is dark whatever its shadow says,
// and counting those made modern's town look many times worse than it is; the raw figure over
// every covered pixel is printed beside the one asserted.
#include <cmath>
#include <cstdio>

#include "core/reference/shadow_error.hpp"
#include "core/reference/shadow_truth.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

constexpr int kW = 240, kH = 180;
// Guards at the figures measured (modern 7.1 % and 1.9 % of pixels on the wrong side of 0.5,
// legacy 5.9 % and 4.7 %, over 5,880 px facing the sun), with room for driver noise. Modern was
// at 8.5 % and 3.9 % while cascade contribution culling counted texels: at 512, cascades 2 and 3
// dropped whole houses and their shadows on the ground (docs/shadows.md, "Culling").
constexpr double kModernLimit = 0.08, kLegacyLimit = 0.075;
constexpr double kModernWrongLimit = 0.025;

core::Frame render(const std::string& backend, const core::FramePlan& plan) {
  platform::Session s = open_or_fail(backend, backend == "modern" ? "egl" : "osmesa", kW, kH);
  return render_or_fail(s, plan, {"shadow", "depth", "direct"});
}

TEST(TownShadows, both_backends_against_the_rays_on_surfaces_facing_the_sun) {
  const core::Scene town = core::load_scene("builtin:town?blocks=16&seed=1").value();
  const core::FramePlan plan = plan_for(town, kW, kH);
  const core::ShadowReference ref = core::shadow_reference(town, plan);
  const core::Frame modern = render("modern", plan);
  const core::Frame legacy = render("legacy", plan);
  core::ShadowError e[2];
  const core::Frame* frames[2] = {&modern, &legacy};
  for (int b = 0; b < 2; ++b) {
    const auto& a = frames[b]->aovs;
    e[b] = core::shadow_error(a.at(core::AovId::kShadow), a.at(core::AovId::kDepth),
                              a.at(core::AovId::kDirect), ref);
    std::printf("%s: mean |shadow - reference| %.2f %% over %zu px facing the sun (%.2f %% wrong "
                "side of 0.5); raw, over %zu covered px: %.2f %%\n",
                b == 0 ? "modern" : "legacy", 100.0 * e[b].lit_facing.mean_abs,
                e[b].lit_facing.pixels, 100.0 * e[b].lit_facing.wrong_share, e[b].all.pixels,
                100.0 * e[b].all.mean_abs);
    EXPECT_GT(e[b].lit_facing.pixels, size_t(kW * kH / 10)) << "the town fills much of the view";
    EXPECT_LT(e[b].lit_facing.pixels, e[b].all.pixels) << "some covered faces face away";
  }
  EXPECT_LT(e[0].lit_facing.mean_abs, kModernLimit);
  EXPECT_LT(e[0].lit_facing.wrong_share, kModernWrongLimit) << "a caster's shadow went missing";
  EXPECT_LT(e[1].lit_facing.mean_abs, kLegacyLimit);
}

}  // namespace
