// Ambient rigs from real light: scenes lit only by an HDR environment map agree across backends as
// other rigs do. The map is projected once, in core; both backends get its SH through the plan
// (the modern shader as a polynomial, the legacy path as its sphere table).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>

#include "core/reference/consistency.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "core/sh/environment.hpp"
#include "core/sh/rig.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using namespace testing_gl;

const std::vector<std::string> kAovs = {"ambient", "direct", "normal", "depth"};

core::ConsistencyReport compare(const char* what, const core::Scene& scene, int w, int h,
                                core::Frame* modern = nullptr) {
  const core::FramePlan plan = plan_for(scene, w, h);
  // The plan's SH is the rig's environment, turned into view space, and nothing else.
  const core::Sh9 expect = core::rig_to_sh(scene.light_rig, glm::mat3(plan.view));
  for (int i = 0; i < 9; ++i) EXPECT_LT(glm::length(plan.light_sh_view[i] - expect[i]), 1e-5f);
  core::Frame m, l;
  {
    platform::Session s = open_or_fail("modern", "egl", w, h);
    m = render_or_fail(s, plan, kAovs);
  }
  {
    platform::Session s = open_or_fail("legacy", "osmesa", w, h);
    l = render_or_fail(s, plan, kAovs);
  }
  const core::ConsistencyReport r = core::compare_backends(m, l);
  std::printf("[environment %s %dx%d] %s\n", what, w, h, r.summary().c_str());
  if (modern) *modern = std::move(m);
  return r;
}

TEST(EnvironmentBackends, the_duck_under_the_venice_sunset_hdri_agrees_on_both_backends) {
  core::LoadOptions options;
  options.allow_outside_files = true;  // the map is in tests/assets, one folder up
  auto scene =
      core::load_scene(std::string(TWINLIGHT_TEST_SCENES) + "/duck_venice.scene.json", options);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_TRUE(scene->light_rig.environment.has_value());
  EXPECT_EQ(scene->sun.intensity, 0.0f) << "lit by the environment only";
  core::Frame m;
  const core::ConsistencyReport r = compare("duck_venice", *scene, 320, 240, &m);
  EXPECT_GT(r.covered, 10000u);
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  // The steep band is mostly the floor: one normal, so one lookup of the legacy 8-bit table. The
  // sun lobe widens the red channel's range, so one step of its encoding is 0.005: the floor
  // reads 0.5920 there against the SH's 0.5865 (49.8 dB; 55 to 57 dB with a 96 to 256 table).
  EXPECT_GE(r.ambient_steep.psnr_db, 48.0);
  EXPECT_LT(r.coverage_mismatch, r.covered / 50);
  // The modern path shows core's number: the floor's ambient is the SH at +Y.
  const glm::vec3 floor = rgb_at(m.aovs.at(core::AovId::kAmbient), 320, 40, 200);
  const glm::vec3 expect = core::sh_eval(core::rig_to_sh(scene->light_rig), {0, 1, 0});
  std::printf("floor ambient: modern %.5f %.5f %.5f, core %.5f %.5f %.5f\n", floor.r, floor.g,
              floor.b, expect.r, expect.g, expect.b);
  EXPECT_LT(glm::length(floor - expect), 1e-4f);
}

class EnvironmentBackendsGenerated : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("twinlight_env_gl_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    // A sky with a sun 25 degrees up (1 degree across, ~8x the sky's irradiance) and a dim ground.
    const int w = 256, h = 128;
    const glm::dvec3 sun = glm::normalize(glm::dvec3(-0.6, 0.45, -0.5));
    std::vector<float> rgb(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const glm::dvec3 d = core::latlong_texel_direction(x, y, w, h);
        glm::dvec3 l = d.y > 0 ? glm::mix(glm::dvec3(0.9, 0.85, 0.8), glm::dvec3(0.25, 0.4, 0.85),
                                          std::sqrt(d.y))
                               : glm::dvec3(0.15, 0.12, 0.1);
        if (glm::dot(d, sun) > std::cos(0.035)) l += glm::dvec3(3000, 2800, 2400);
        for (int c = 0; c < 3; ++c) rgb[(size_t(y) * w + x) * 3 + c] = float(l[c]);
      }
    }
    const std::string map = (dir_ / "sky.exr").string();
    auto out = OIIO::ImageOutput::create(map);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(map, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
    out->close();
  }
  void TearDown() override { fs::remove_all(dir_); }
  core::Scene load(const std::string& body) {
    const fs::path file = dir_ / "sky.scene.json";
    std::ofstream(file) << R"({"gltf": "builtin:default", "sun": {"intensity": 0}, )" << body
                        << "}";
    auto s = core::load_scene(file.string());
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    return s.ok() ? std::move(*s) : core::Scene{};
  }
  fs::path dir_;
};

TEST_F(EnvironmentBackendsGenerated, builtin_default_under_a_sunny_sky_agrees_to_50_db) {
  const core::Scene s = load(
      R"("volumes": [], "rigs": {"light": {"environment": {"image": "sky.exr", "rotation_deg": 25}}})");
  const core::ConsistencyReport r = compare("sunny sky, no volume", s, 320, 240);
  EXPECT_GT(r.ambient_front.pixels, 10000u);
  EXPECT_GE(r.ambient_front.psnr_db, 50.0);
  EXPECT_GE(r.ambient_steep.psnr_db, 50.0);
}

TEST_F(EnvironmentBackendsGenerated, an_environment_dark_rig_blends_inside_the_volume_on_both) {
  // builtin:default's indoor volume blends toward the dark rig: here the same map, dimmed.
  const core::Scene s = load(R"("rigs": {"light": {"environment": {"image": "sky.exr"}},
      "dark": {"environment": {"image": "sky.exr", "intensity": 0.15}}})");
  ASSERT_FALSE(s.volumes.empty());
  const core::ConsistencyReport r = compare("sunny sky, dark rig in the volume", s, 320, 240);
  // docs/consistency.md's bar; the volume's per-vertex blend on the legacy path costs some dB.
  EXPECT_GE(r.ambient_front.psnr_db, 40.0);
  EXPECT_GE(r.ambient_steep.psnr_db, 40.0);
}

}  // namespace
