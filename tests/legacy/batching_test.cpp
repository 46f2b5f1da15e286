// The legacy path's merged static draws (core/plan/static_batches.hpp) against every object drawn
// by its own list: the colour image and every legacy AOV, on the town and on builtin:default.
// Main-view contribution culling is off in both (it removes single objects, which a batch cannot),
// so both frames draw the same geometry. A merged vertex is placed in world space on the CPU
// instead of by GL's modelview, so a depth or an edge may round differently: the figures are
// printed, and the bound below (0.1 % of the pixels in any image) holds the measured worst, 0.03 %
// (the town's shadow AOV), with room; the depth AOV is compared to 0.1 % of the depth.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

namespace {

using namespace testing_gl;
constexpr int kW = 640, kH = 480;
const std::vector<std::string> kAovs = {"ambient", "direct", "normal", "depth", "volume", "shadow"};

struct Difference {
  size_t pixels = 0;  // pixels whose value differs at all
  float max = 0.0f;   // the largest difference of one channel
};

// `relative`: a difference up to this fraction of the value is taken as equal (the depth AOV: a
// merged vertex's depth may differ in the depth buffer's last bit, 8 % of the town's pixels).
Difference compare(const std::vector<float>& a, const std::vector<float>& b, int channels,
                   float relative = 0.0f) {
  Difference d;
  for (size_t p = 0; p < a.size() / size_t(channels); ++p) {
    bool differs = false;
    for (int c = 0; c < channels; ++c) {
      const float e = std::abs(a[p * channels + c] - b[p * channels + c]);
      differs = differs || e > relative * std::abs(a[p * channels + c]);
      d.max = std::max(d.max, e);
    }
    d.pixels += differs;
  }
  return d;
}

core::Frame render(platform::Session& s, const core::Scene& scene, bool batching,
                   size_t* batches_drawn) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.target = core::PlanTarget::kLegacy;
  ps.main_contribution_px = 0.0f;
  ps.legacy_batches.enabled = batching;
  const core::FramePlan plan = core::plan_frame(scene, scene.camera, ps);
  if (batches_drawn) *batches_drawn = plan.legacy_batches.main.size();
  core::Frame colour = render_or_fail(s, plan, {});
  core::Frame f = render_or_fail(s, plan, kAovs);
  f.color = std::move(colour.color);
  return f;
}

// Returns the worst share of differing pixels over the colour image and the AOVs.
double expect_batched_equals_unbatched(const core::Scene& scene, const char* name) {
  platform::Session s = open_or_fail("legacy", "osmesa", kW, kH);
  size_t drawn = 0;
  const core::Frame off = render(s, scene, false, nullptr);
  const core::Frame on = render(s, scene, true, &drawn);
  const core::Frame off_again = render(s, scene, false, nullptr);  // the lists swap back cleanly
  EXPECT_GT(drawn, 0u) << name << ": no batch drawn";
  EXPECT_EQ(off.color, off_again.color) << name;
  const double total = double(kW) * kH;
  std::vector<float> a(off.color.begin(), off.color.end()), b(on.color.begin(), on.color.end());
  Difference colour = compare(a, b, 4);
  std::printf("%s: %zu batches drawn; colour: %zu px differ (%.4f %%), max %.0f/255\n", name,
              drawn, colour.pixels, 100.0 * colour.pixels / total, colour.max);
  double worst = colour.pixels / total;
  for (const auto& [id, aov] : off.aovs) {
    const float relative = id == core::AovId::kDepth ? 1e-3f : 0.0f;
    const Difference d = compare(aov.data, on.aovs.at(id).data, aov.channels, relative);
    std::printf("%s: %-8s %zu px differ (%.4f %%), max %.4f\n", name,
                std::string(core::aov_name(id)).c_str(), d.pixels, 100.0 * d.pixels / total,
                d.max);
    worst = std::max(worst, d.pixels / total);
  }
  return worst;
}

TEST(LegacyBatching, town_batched_frames_equal_unbatched_ones) {
  const core::Scene town = core::load_scene("builtin:town?blocks=64&seed=1").value();
  EXPECT_LE(expect_batched_equals_unbatched(town, "town 64"), 0.001);
}

TEST(LegacyBatching, default_scene_batched_frames_equal_unbatched_ones) {
  EXPECT_LE(expect_batched_equals_unbatched(default_scene(), "default"), 0.001);
}

}  // namespace
