// Every model of tests/assets/models renders on both backends from its scene file in
// tests/scenes/assets/: the model fills a real share of the picture, the two backends' lighting
// AOVs agree (ambient >= 50 dB, the per-pixel sun >= 45 dB), and their sRGB colours (base-colour
// textures included) agree to 42 dB over the pixels both saw as the same surface.
// Shadows are planned off here: each backend's shadow has its own test and tolerance.
#include <cmath>
#include <cstdio>

#include "core/reference/consistency.hpp"
#include "core/reference/image_compare.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

constexpr int kW = 320, kH = 240;

struct AssetCase {
  const char* scene;  // file in tests/scenes/assets
  bool textured;      // the model samples a base-colour texture
};

const AssetCase kCases[] = {
    {"box", false}, {"cesium_man", true},       {"cornell_box", false},    {"duck", true},
    {"fox", true},  {"japanese_temple", false}, {"stanford_bunny", false},
};

core::FramePlan plan_without_shadows(const core::Scene& scene, bool textures) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.shadows.enabled = false;
  ps.legacy_shadow.enabled = false;
  ps.drop_shadow = false;
  core::FramePlan plan = core::plan_frame(scene, scene.camera, ps);
  if (!textures) {
    for (core::DrawItem& d : plan.draws) d.texture = -1;
  }
  return plan;
}

core::Frame render(const std::string& backend, const core::FramePlan& plan) {
  platform::Session s = open_or_fail(backend, backend == "modern" ? "egl" : "osmesa", kW, kH);
  return render_or_fail(s, plan, {"ambient", "direct", "normal", "depth"});
}

// Pixels both backends saw at the same depth (0.5 %), for the textured-versus-untextured means.
// Looser than core::compare_backends' covered pixels, which also need the normals to agree.
std::vector<uint8_t> covered_mask(const core::Frame& a, const core::Frame& b) {
  const auto& da = a.aovs.at(core::AovId::kDepth).data;
  const auto& db = b.aovs.at(core::AovId::kDepth).data;
  std::vector<uint8_t> mask(da.size(), 0);
  for (size_t i = 0; i < da.size(); ++i) {
    mask[i] = da[i] > 0.0f && db[i] > 0.0f && std::abs(da[i] - db[i]) <= 0.005f * da[i];
  }
  return mask;
}

double mean_abs_difference(const core::Frame& a, const core::Frame& b,
                           const std::vector<uint8_t>& mask) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    for (int c = 0; c < 3; ++c) sum += std::abs(a.color[4 * i + c] - b.color[4 * i + c]) / 255.0;
    n += 3;
  }
  return n ? sum / double(n) : 0.0;
}

class AssetScenes : public ::testing::TestWithParam<AssetCase> {};

TEST_P(AssetScenes, renders_on_both_backends_and_they_agree) {
  const AssetCase& c = GetParam();
  const std::string file =
      std::string(TWINLIGHT_TEST_SCENES) + "/assets/" + c.scene + ".scene.json";
  auto scene = core::load_scene(file);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const core::FramePlan plan = plan_without_shadows(*scene, true);
  const core::Frame m = render("modern", plan);
  const core::Frame l = render("legacy", plan);
  ASSERT_FALSE(m.color.empty());
  ASSERT_FALSE(l.color.empty());
  const core::ConsistencyReport r = core::compare_backends(m, l);
  const std::vector<uint8_t> mask = covered_mask(m, l);
  std::printf("[asset %s %dx%d] %s\n", c.scene, kW, kH, r.summary().c_str());
  EXPECT_GT(r.covered, size_t(kW * kH) / 8) << "the scene file's camera misses the model";
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  EXPECT_GE(r.direct_front.psnr_db, 45.0);  // per pixel on both: the legacy sun cube
  EXPECT_GE(r.direct_all.psnr_db, 45.0);
  EXPECT_GE(r.color.psnr_db, 42.0);
  EXPECT_LT(r.coverage_mismatch, r.covered / 50);  // silhouettes only: under 2%
  if (!c.textured) return;
  // The texture is really sampled, on each backend: without it the picture changes.
  const core::FramePlan flat = plan_without_shadows(*scene, false);
  const double dm = mean_abs_difference(m, render("modern", flat), mask);
  const double dl = mean_abs_difference(l, render("legacy", flat), mask);
  std::printf("[asset %s] mean |textured - untextured| colour: modern %.4f legacy %.4f\n", c.scene,
              dm, dl);
  EXPECT_GT(dm, 0.01);
  EXPECT_GT(dl, 0.01);
  EXPECT_NEAR(dm, dl, 0.25 * dm);  // the same texels on both
}

INSTANTIATE_TEST_SUITE_P(Models, AssetScenes, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<AssetCase>& info) {
                           return std::string(info.param.scene);
                         });

}  // namespace
