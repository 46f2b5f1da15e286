// HDR environment maps as ambient rigs (core/sh/environment.hpp, core/scene_io/environment_map.hpp,
// the scene file's RIG.environment): the mapping, the projection against closed forms and brute
// force, rotation, the cache, the 4k load time, bad input, and the error figures of
// docs/sh-and-rigs.md (Environment.figure_*: run them to print the figures).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/scene_io/environment_map.hpp"
#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_file.hpp"
#include "core/sh/environment.hpp"
#include "core/sh/rig.hpp"
#include "core/sh/sh.hpp"
#include "core/sh/tone_map.hpp"

using namespace twinlight;  // core::

namespace fs = std::filesystem;

namespace {

constexpr double kPi = std::numbers::pi;

using Radiance = std::function<glm::dvec3(const glm::dvec3&)>;

// A map whose texel (x, y) holds L at its centre's direction.
core::EnvironmentImage make_map(int width, const Radiance& radiance) {
  core::EnvironmentImage m;
  m.width = width;
  m.height = width / 2;
  m.rgb.resize(size_t(m.width) * m.height * 3);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const glm::dvec3 l = radiance(core::latlong_texel_direction(x, y, m.width, m.height));
      float* t = &m.rgb[(size_t(y) * m.width + x) * 3];
      t[0] = float(l.r);
      t[1] = float(l.g);
      t[2] = float(l.b);
    }
  }
  return m;
}

// Writes float RGB (.exr, zip) or RGBE (.hdr) through OpenImageIO.
void write_map(const std::string& path, const core::EnvironmentImage& m) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << path;
  OIIO::ImageSpec spec(m.width, m.height, 3, OIIO::TypeDesc::FLOAT);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, m.rgb.data())) << out->geterror();
  out->close();
}

core::Sh9 project(const core::EnvironmentImage& m, unsigned threads = 0) {
  core::Result<core::Sh9> sh = core::project_latlong(m.view(), threads);
  EXPECT_TRUE(sh.ok()) << (sh.ok() ? "" : sh.error().message);
  return sh.ok() ? *sh : core::Sh9{};
}

// E(n) / pi of the map's SH9, as the rig gives it.
core::Sh9 ambient_of(const core::Sh9& radiance_sh, float rotation_deg = 0.0f) {
  core::EnvironmentDesc env;
  env.radiance_sh = radiance_sh;
  env.rotation_deg = rotation_deg;
  return core::environment_to_sh(env);
}

glm::dvec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

double luminance(const glm::dvec3& c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

// The band-1 direction of a radiance SH (L11 x, L1-1 y, L10 z), for where a map is bright.
glm::dvec3 band1_direction(const core::Sh9& sh) {
  return glm::normalize(glm::dvec3(sh[3].g, sh[1].g, sh[2].g));
}

// A bright patch of 3 degrees' radius around `toward` on a black map.
Radiance patch(const glm::dvec3& toward) {
  const glm::dvec3 c = glm::normalize(toward);
  return [c](const glm::dvec3& d) {
    return glm::dot(d, c) > std::cos(3.0 * kPi / 180.0) ? glm::dvec3(10.0) : glm::dvec3(0.0);
  };
}

// The sky of the figures: blue above, brighter toward the horizon, a dim warm ground; optionally a
// sun of 1 degree's radius whose irradiance head-on is about 8x the whole sky's at the zenith.
const glm::dvec3 kSunDir = glm::normalize(glm::dvec3(0.55, 0.5, -0.67));
glm::dvec3 sky(const glm::dvec3& d, bool sun) {
  glm::dvec3 l =
      d.y >= 0 ? glm::mix(glm::dvec3(0.9, 0.85, 0.8), glm::dvec3(0.25, 0.4, 0.85), std::sqrt(d.y))
               : glm::dvec3(0.12, 0.1, 0.08) * (1.0 + d.y * 0.5);
  if (sun && glm::dot(d, kSunDir) > std::cos(1.0 * kPi / 180.0))
    l += glm::dvec3(14000, 13000, 11000);
  return l;
}

// A fresh folder under the system temp folder, removed at the end of the test.
class EnvironmentFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("twinlight_env_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    core::clear_environment_cache();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write_text(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  // A scene file on builtin:default whose light rig is `rig` (a JSON object).
  std::string scene_with_rig(const std::string& rig) {
    return write_text("env.scene.json",
                      R"({"gltf": "builtin:default", "rigs": {"light": )" + rig + "}}");
  }
  // The error of loading the scene file `file`, which must fail with one line.
  std::string error_of(const std::string& file, core::LoadOptions options = {}) {
    core::Result<core::Scene> r = core::load_scene_file(file, options);
    EXPECT_FALSE(r.ok()) << "expected an error for " << file;
    if (r.ok()) return "";
    std::printf("  error: %s\n", r.error().message.c_str());
    EXPECT_EQ(r.error().kind, core::ErrorKind::kBadInput);
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "an error is one line";
    return r.error().message;
  }
  fs::path dir_;
};

// ---- the mapping ----------------------------------------------------------------------------

TEST(Environment, mapping_centre_looks_down_minus_z_top_row_is_plus_y_u_grows_toward_plus_x) {
  auto near = [](const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(core::latlong_direction(0.5, 0.5), {0, 0, -1}));
  EXPECT_TRUE(near(core::latlong_direction(0.75, 0.5), {1, 0, 0}));
  EXPECT_TRUE(near(core::latlong_direction(0.25, 0.5), {-1, 0, 0}));
  EXPECT_TRUE(near(core::latlong_direction(0.0, 0.5), {0, 0, 1}));
  EXPECT_TRUE(near(core::latlong_direction(0.3, 0.0), {0, 1, 0}));
  EXPECT_TRUE(near(core::latlong_direction(0.3, 1.0), {0, -1, 0}));
  // The stated formulas, u = 0.5 + atan2(d.x, -d.z) / 2pi, v = acos(d.y) / pi, invert it.
  std::mt19937 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 d = random_unit(rng);
    const glm::dvec2 uv = core::latlong_uv(d);
    EXPECT_NEAR(uv.x, 0.5 + std::atan2(d.x, -d.z) / (2 * kPi), 1e-12);
    EXPECT_NEAR(uv.y, std::acos(d.y) / kPi, 1e-12);
    EXPECT_LT(glm::length(core::latlong_direction(uv.x, uv.y) - d), 1e-9);
  }
  // Row 0 of the image is the top: a texel of the first row looks nearly straight up.
  EXPECT_GT(core::latlong_texel_direction(10, 0, 64, 32).y, 0.99);
  // The weights add up to the sphere's 4 pi (midpoint rule in theta: O(1/H^2)).
  double total = 0;
  for (int y = 0; y < 256; ++y) total += 512 * core::latlong_texel_weight(y, 512, 256);
  EXPECT_NEAR(total, 4 * kPi, 1e-4);
}

TEST(Environment, a_bright_patch_is_lit_from_where_the_mapping_puts_it) {
  // Where the image is bright, in image terms, and where the SH must say the light comes from.
  struct Case {
    glm::dvec3 dir;
    const char* where;
  };
  for (const Case& c : {Case{{0, 0, -1}, "image centre"}, Case{{1, 0, 0}, "u = 0.75"},
                        Case{{0, 0, 1}, "left/right edge"}, Case{{0, 1, 0}, "top row"},
                        Case{glm::normalize(glm::dvec3(-0.3, 0.4, 0.5)), "off-axis"}}) {
    const core::Sh9 sh = project(make_map(256, patch(c.dir)));
    const glm::dvec3 got = band1_direction(sh);
    std::printf("patch at %s (%.2f %.2f %.2f): SH light from (%.3f %.3f %.3f)\n", c.where, c.dir.x,
                c.dir.y, c.dir.z, got.x, got.y, got.z);
    EXPECT_GT(glm::dot(got, c.dir), 0.9999) << c.where;
  }
  // The texel itself: the patch at the centre lies at the image's centre texels.
  const core::EnvironmentImage m = make_map(256, patch({0, 0, -1}));
  EXPECT_GT(m.rgb[(size_t(64) * 256 + 128) * 3], 0.0f);
  EXPECT_EQ(m.rgb[(size_t(64) * 256 + 0) * 3], 0.0f);
}

// ---- the projection against closed forms ----------------------------------------------------

TEST(Environment, constant_sky_gives_E_over_pi_equal_to_L_exactly) {
  const glm::dvec3 l(0.3, 0.5, 2.0);
  for (int width : {8, 64, 1024}) {
    const core::Sh9 sh = project(make_map(width, [&](const glm::dvec3&) { return l; }));
    const core::Sh9 amb = ambient_of(sh);
    std::mt19937 rng(1);
    double worst = 0;
    for (int i = 0; i < 200; ++i) {
      const glm::dvec3 e(core::sh_eval(amb, glm::vec3(random_unit(rng))));
      worst = std::max(worst, glm::length((e - l) / l));
    }
    std::printf("constant sky %dx%d: max relative |E/pi - L| %.2e\n", width, width / 2, worst);
    EXPECT_LT(worst, 2e-6);
    for (int i = 1; i < 9; ++i) EXPECT_LT(glm::length(sh[i]), 1e-6f) << i;
  }
  // Brute force agrees up to its own quadrature of max(0, n.d).
  const core::EnvironmentImage m = make_map(256, [&](const glm::dvec3&) { return l; });
  const std::vector<glm::dvec3> normals = core::fibonacci_sphere(50);
  for (const glm::dvec3& e : core::latlong_irradiance_over_pi(m.view(), normals)) {
    EXPECT_LT(glm::length((e - l) / l), 1e-3);
  }
}

TEST(Environment, a_map_of_bands_0_to_2_projects_exactly) {
  // L(d) = 1 + d.a + 0.5 (d.y)^2 >= 0; E/pi = 1 + (2/3) n.a + 0.5 (1/3 + (3 (n.y)^2 - 1) / 12).
  const glm::dvec3 a = glm::normalize(glm::dvec3(0.3, 0.5, -0.8)) * 0.9;
  auto radiance = [&](const glm::dvec3& d) {
    return glm::dvec3(1.0 + glm::dot(d, a) + 0.5 * d.y * d.y);
  };
  auto exact = [&](const glm::dvec3& n) {
    return 1.0 + (2.0 / 3.0) * glm::dot(n, a) + 0.5 * (1.0 / 3.0 + (3 * n.y * n.y - 1) / 12.0);
  };
  const core::EnvironmentImage m = make_map(128, radiance);
  const core::Sh9 amb = ambient_of(project(m));
  const std::vector<glm::dvec3> normals = core::fibonacci_sphere(300);
  const std::vector<glm::dvec3> brute = core::latlong_irradiance_over_pi(m.view(), normals);
  double worst_sh = 0, worst_bf = 0;
  for (size_t i = 0; i < normals.size(); ++i) {
    worst_sh = std::max(worst_sh,
                        std::abs(core::sh_eval(amb, glm::vec3(normals[i])).r - exact(normals[i])));
    worst_bf = std::max(worst_bf, std::abs(brute[i].r - exact(normals[i])));
  }
  std::printf("bands 0..2 sky 128x64: max |SH9 - exact| %.2e, max |brute force - exact| %.2e\n",
              worst_sh, worst_bf);
  EXPECT_LT(worst_sh, 5e-6);
  EXPECT_LT(worst_bf, 2e-3);
}

// L(d) = max(0, d.y), a clamped-cosine sky. Its SH9 irradiance, with t = n.y:
// E9/pi = 1/4 + t/3 + (5/128)(3t^2 - 1); its exact irradiance is the overlap of two clamped
// cosines an angle g = acos(t) apart: E/pi = (2/3)((pi - g) cos g + sin g) / pi.
TEST(Environment, clamped_cosine_sky_matches_its_closed_forms) {
  auto sh9_closed = [](double t) { return 0.25 + t / 3.0 + (5.0 / 128.0) * (3 * t * t - 1); };
  auto exact = [](double t) {
    const double g = std::acos(std::clamp(t, -1.0, 1.0));
    return (2.0 / 3.0) * ((kPi - g) * std::cos(g) + std::sin(g)) / kPi;
  };
  const core::EnvironmentImage m =
      make_map(512, [](const glm::dvec3& d) { return glm::dvec3(std::max(0.0, d.y)); });
  const core::Sh9 amb = ambient_of(project(m));
  const std::vector<glm::dvec3> normals = core::fibonacci_sphere(400);
  const std::vector<glm::dvec3> brute = core::latlong_irradiance_over_pi(m.view(), normals);
  double worst_sh = 0, worst_bf = 0, worst_trunc = 0;
  for (size_t i = 0; i < normals.size(); ++i) {
    const double t = normals[i].y;
    const double e9 = core::sh_eval(amb, glm::vec3(normals[i])).r;
    worst_sh = std::max(worst_sh, std::abs(e9 - sh9_closed(t)));
    worst_bf = std::max(worst_bf, std::abs(brute[i].r - exact(t)));
    worst_trunc = std::max(worst_trunc, std::abs(e9 - brute[i].r));
  }
  std::printf(
      "clamped-cosine sky 512x256: max |SH9 - closed form| %.2e, max |brute - exact| "
      "%.2e, max |SH9 - brute| %.4f (closed-form truncation: %.4f at t = 1)\n",
      worst_sh, worst_bf, worst_trunc, exact(1.0) - sh9_closed(1.0));
  EXPECT_LT(worst_sh, 1e-4);
  EXPECT_LT(worst_bf, 1e-4);
  // The truncation itself: largest head-on (2/3 against 0.6615) and at the bottom.
  EXPECT_NEAR(worst_trunc,
              std::max(std::abs(exact(1) - sh9_closed(1)), std::abs(exact(-1) - sh9_closed(-1))),
              2e-3);
}

TEST(Environment, the_result_does_not_depend_on_the_number_of_threads) {
  const core::EnvironmentImage m = make_map(512, [](const glm::dvec3& d) { return sky(d, true); });
  const core::Sh9 one = project(m, 1), seven = project(m, 7), any = project(m, 0);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(one[i], seven[i]) << i;
    EXPECT_EQ(one[i], any[i]) << i;
  }
}

// ---- rotation -------------------------------------------------------------------------------

TEST(Environment, a_rotated_map_has_the_rotated_sh) {
  // Turning the map by 90 degrees counter-clockwise seen from above moves what it shows along d to
  // R d: texel column x of the turned map is column x + W/4 of the original.
  const core::EnvironmentImage m = make_map(256, [](const glm::dvec3& d) {
    return sky(d, true) + patch({-0.2, 0.3, -1})(d);
  });
  core::EnvironmentImage turned = m;
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        turned.rgb[(size_t(y) * m.width + x) * 3 + c] =
            m.rgb[(size_t(y) * m.width + (x + m.width / 4) % m.width) * 3 + c];
      }
    }
  }
  const core::Sh9 sh = project(m), sh_turned = project(turned);
  const core::Sh9 rotated = core::sh_rotate(sh, core::environment_rotation(90.0f));
  const core::Sh9 by_key = ambient_of(sh, 90.0f), turned_amb = ambient_of(sh_turned);
  double worst = 0, scale = 0;
  for (int i = 0; i < 9; ++i) {
    worst = std::max(worst, double(glm::length(rotated[i] - sh_turned[i])));
    worst = std::max(worst, double(glm::length(by_key[i] - turned_amb[i])));
    scale = std::max(scale, double(glm::length(sh[i])));
  }
  std::printf("map turned 90 degrees: max |SH(turned map) - R SH(map)| %.2e (largest |L| %.3f)\n",
              worst, scale);
  EXPECT_LT(worst, 2e-5 * scale);
  // Counter-clockwise seen from above: the patch at -Z (the image centre) comes from -X.
  const core::Sh9 p = ambient_of(project(make_map(128, patch({0, 0, -1}))), 90.0f);
  EXPECT_GT(glm::dot(band1_direction(p), glm::dvec3(-1, 0, 0)), 0.9999);
  // Any angle: the map sampled at R^-1 d projects to the SH turned by R (up to the map's
  // resolution, the sky being smooth here).
  const float deg = 33.0f;
  const glm::dmat3 r_inv = glm::transpose(glm::dmat3(core::environment_rotation(deg)));
  const core::Sh9 resampled = project(make_map(512, [&](const glm::dvec3& d) {
    return glm::dvec3(1.0 + 0.5 * std::max(0.0, (r_inv * d).x) +
                      0.3 * (r_inv * d).z * (r_inv * d).z);
  }));
  const core::Sh9 base = project(make_map(512, [&](const glm::dvec3& d) {
    return glm::dvec3(1.0 + 0.5 * std::max(0.0, d.x) + 0.3 * d.z * d.z);
  }));
  const core::Sh9 turned_base = core::sh_rotate(base, core::environment_rotation(deg));
  double worst_any = 0;
  for (int i = 0; i < 9; ++i)
    worst_any = std::max(worst_any, double(glm::length(turned_base[i] - resampled[i])));
  std::printf("map turned %.0f degrees (resampled): max |difference| %.2e\n", deg, worst_any);
  EXPECT_LT(worst_any, 1e-4);
}

// ---- files, the scene file and the cache ----------------------------------------------------

TEST_F(EnvironmentFiles, scene_file_key_alone_and_added_to_axes_and_lights) {
  const core::EnvironmentImage m = make_map(64, [](const glm::dvec3& d) { return sky(d, false); });
  write_map(path("sky.exr"), m);
  const core::Sh9 sh = project(m);
  // Alone, relative to the scene file's folder, with intensity and rotation.
  auto alone = core::load_scene_file(scene_with_rig(
      R"({"environment": {"image": "sky.exr", "intensity": 2.5, "rotation_deg": 40}})"));
  ASSERT_TRUE(alone.ok()) << alone.error().message;
  ASSERT_TRUE(alone->light_rig.environment.has_value());
  const core::EnvironmentDesc& env = *alone->light_rig.environment;
  EXPECT_EQ(env.image, path("sky.exr"));
  EXPECT_FLOAT_EQ(env.intensity, 2.5f);
  EXPECT_FLOAT_EQ(env.rotation_deg, 40.0f);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(env.radiance_sh[i], sh[i]);
  core::Sh9 scaled{};
  for (int i = 0; i < 9; ++i) scaled[i] = sh[i] * 2.5f;
  const core::Sh9 expect = ambient_of(scaled, 40.0f), got = core::rig_to_sh(alone->light_rig);
  for (int i = 0; i < 9; ++i) EXPECT_LT(glm::length(got[i] - expect[i]), 1e-5f) << i;
  // Defaults: intensity 1, rotation 0. Added to axes and lights, the parts sum.
  auto sum = core::load_scene_file(scene_with_rig(
      R"({"axes": {"+y": [0.2, 0.3, 0.4]}, "lights": [{"from": [1, 1, 0], "intensity": 0.5}],
          "environment": {"image": "sky.exr"}})"));
  ASSERT_TRUE(sum.ok()) << sum.error().message;
  core::RigDesc parts = sum->light_rig;
  parts.environment.reset();
  const core::Sh9 total = core::rig_to_sh(sum->light_rig);
  const core::Sh9 expect_total = core::sh_add(core::rig_to_sh(parts), ambient_of(sh));
  for (int i = 0; i < 9; ++i) EXPECT_LT(glm::length(total[i] - expect_total[i]), 1e-5f) << i;
  // In the dark rig too.
  auto dark = core::load_scene_file(write_text(
      "dark.scene.json",
      R"({"gltf": "builtin:default", "rigs": {"dark": {"environment": {"image": "sky.exr"}}}})"));
  ASSERT_TRUE(dark.ok()) << dark.error().message;
  EXPECT_TRUE(dark->dark_rig.environment.has_value());
}

TEST_F(EnvironmentFiles, hdr_and_exr_files_give_the_same_sh_as_the_texels_they_hold) {
  const core::EnvironmentImage m = make_map(128, [](const glm::dvec3& d) { return sky(d, true); });
  write_map(path("sky.exr"), m);
  write_map(path("sky.hdr"), m);
  const core::Sh9 direct = project(m);
  for (const char* name : {"sky.exr", "sky.hdr"}) {
    core::Result<core::EnvironmentImage> back = core::read_environment_image(path(name));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->width, 128);
    core::Result<core::Sh9> sh = core::load_environment_sh(path(name));
    ASSERT_TRUE(sh.ok()) << sh.error().message;
    // EXR float is lossless; RGBE keeps 8 bits of mantissa a texel.
    const float tol = std::string(name) == "sky.exr" ? 1e-6f : 1e-2f;
    for (int i = 0; i < 9; ++i)
      EXPECT_LT(glm::length((*sh)[i] - direct[i]), tol * (glm::length(direct[0]) + 1e-3f))
          << name << i;
  }
}

TEST_F(EnvironmentFiles, projection_is_cached_by_path_and_modification_time) {
  const std::string file = path("sky.exr");
  write_map(file, make_map(64, [](const glm::dvec3& d) { return sky(d, false); }));
  core::Result<core::Sh9> a = core::load_environment_sh(file);
  ASSERT_TRUE(a.ok());
  core::Result<core::Sh9> b = core::load_environment_sh(file);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(core::environment_cache_stats().projections, 1u);
  EXPECT_EQ(core::environment_cache_stats().hits, 1u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ((*a)[i], (*b)[i]);
  // Two scene files naming the same map: still one projection.
  scene_with_rig(R"({"environment": {"image": "sky.exr"}})");
  ASSERT_TRUE(core::load_scene_file(path("env.scene.json")).ok());
  EXPECT_EQ(core::environment_cache_stats().projections, 1u);
  // The file changes (a new modification time): projected again, with its new texels.
  const auto before = fs::last_write_time(file);
  write_map(file, make_map(64, [](const glm::dvec3&) { return glm::dvec3(2.0); }));
  fs::last_write_time(file, before + std::chrono::seconds(2));
  core::Result<core::Sh9> c = core::load_environment_sh(file);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(core::environment_cache_stats().projections, 2u);
  EXPECT_NEAR((*c)[0].r, 2.0 * 2.0 * std::sqrt(kPi), 1e-5);  // L00 of a constant 2: 2 sqrt(4 pi)
}

// A 4096x2048 sky with a sun and per-texel noise (a photograph's grain, so that the file does not
// compress to nothing), written as RGBE .hdr and as float .exr, then loaded as a scene file's map
// is: the file's SH9 is the in-memory map's (to RGBE's 8-bit mantissa, or float), and the cached
// reload gives the same bits. The times are printed, not asserted (speed is the benchmark's:
// core_bench's BM_environment_projection_4k).
TEST_F(EnvironmentFiles, a_4k_map_round_trips_through_hdr_and_exr_and_the_cache) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> grain(0.85f, 1.15f);
  core::EnvironmentImage m = make_map(4096, [](const glm::dvec3& d) { return sky(d, true); });
  for (float& t : m.rgb) t *= grain(rng);
  const core::Sh9 in_memory = project(m);
  for (const char* name : {"sky4k.hdr", "sky4k.exr"}) {
    write_map(path(name), m);
    core::clear_environment_cache();
    const auto t0 = std::chrono::steady_clock::now();
    core::Result<core::Sh9> sh = core::load_environment_sh(path(name));
    const auto t1 = std::chrono::steady_clock::now();
    ASSERT_TRUE(sh.ok()) << sh.error().message;
    core::Result<core::Sh9> again = core::load_environment_sh(path(name));
    const auto t2 = std::chrono::steady_clock::now();
    ASSERT_TRUE(again.ok());
    ASSERT_TRUE(core::read_environment_image(path(name)).ok());
    const auto t3 = std::chrono::steady_clock::now();
    const double load = std::chrono::duration<double>(t1 - t0).count();
    const double cached = std::chrono::duration<double>(t2 - t1).count();
    const double read = std::chrono::duration<double>(t3 - t2).count();
    std::printf(
        "[timing] 4096x2048 %s (%.1f MB): read + project %.3f s (the read alone %.3f s), "
        "again (cached) %.6f s\n",
        name, fs::file_size(path(name)) / 1e6, load, read, cached);
    // RGBE keeps 8 bits of mantissa per texel (0.4 % a step, averaging out over 8M texels).
    const float tol = std::string(name).ends_with(".hdr") ? 5e-3f : 1e-5f;
    for (int k = 0; k < 9; ++k) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR((*sh)[k][c], in_memory[k][c], tol * std::abs(in_memory[0][c])) << name << k;
        EXPECT_EQ((*again)[k][c], (*sh)[k][c]) << name << " cached " << k;
      }
    }
  }
  EXPECT_GT(in_memory[0].r, 0.0f);
}

// ---- bad input ------------------------------------------------------------------------------

TEST_F(EnvironmentFiles, bad_maps_are_one_line_errors_naming_the_file_and_the_key_path) {
  const std::string key = path("env.scene.json") + ": rigs.light.environment.image: ";
  auto expect_error = [&](const std::string& image, const std::string& problem) {
    const std::string m =
        error_of(scene_with_rig(R"({"environment": {"image": ")" + image + "\"}}"));
    EXPECT_EQ(m.rfind(key, 0), 0u) << m;
    EXPECT_NE(m.find(problem), std::string::npos) << m;
  };
  // Not 2:1.
  core::EnvironmentImage square = make_map(64, [](const glm::dvec3&) { return glm::dvec3(1); });
  square.height = 64;
  square.rgb.resize(size_t(64) * 64 * 3, 1.0f);
  write_map(path("square.exr"), square);
  expect_error("square.exr",
               path("square.exr") + ": not a 2:1 lat-long map of at least 8x4 texels: 64x64");
  // A NaN, an infinite and a negative texel, each named.
  for (const auto& [name, value, what] :
       {std::tuple{"nan.exr", std::nanf(""), "is NaN"},
        std::tuple{"inf.exr", std::numeric_limits<float>::infinity(), "is infinite"},
        std::tuple{"negative.exr", -0.5f, "is negative"}}) {
    core::EnvironmentImage m = make_map(64, [](const glm::dvec3&) { return glm::dvec3(1); });
    m.rgb[(size_t(7) * 64 + 5) * 3 + 1] = value;
    write_map(path(name), m);
    expect_error(name, path(name) + ": texel (5, 7) " + what);
  }
  // An 8-bit PNG (display-referred: its sun is clipped).
  {
    auto out = OIIO::ImageOutput::create(path("ldr.png"));
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(64, 32, 3, OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> px(64 * 32 * 3, 200);
    ASSERT_TRUE(out->open(path("ldr.png"), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
  }
  expect_error("ldr.png", path("ldr.png") + ": not an HDR image (uint8 texels");
  // Missing, not an image, a folder.
  expect_error("missing.hdr", path("missing.hdr") + ": no such file");
  write_text("junk.hdr", "not an image at all");
  expect_error("junk.hdr", path("junk.hdr") + ": cannot read");
  fs::create_directories(dir_ / "folder.exr");
  expect_error("folder.exr", "is a directory");
  // The key's own problems.
  auto rig_error = [&](const std::string& rig, const std::string& at, const std::string& problem) {
    const std::string m = error_of(scene_with_rig(rig));
    EXPECT_NE(m.find(path("env.scene.json") + ": " + at + ": " + problem), std::string::npos) << m;
  };
  rig_error(R"({"environment": {}})", "rigs.light.environment.image", "required key is missing");
  rig_error(R"({"environment": {"image": ""}})", "rigs.light.environment.image",
            "must not be empty");
  rig_error(R"({"environment": {"image": 3}})", "rigs.light.environment.image",
            "expected a string");
  rig_error(R"({"environment": {"image": "sky.hdr", "gain": 2}})", "rigs.light.environment.gain",
            "unknown key (expected one of: image, intensity, rotation_deg)");
  rig_error(R"({"environment": {"image": "sky.hdr", "intensity": -1}})",
            "rigs.light.environment.intensity", "must be >= 0");
  rig_error(R"({"environment": {"image": "sky.hdr", "rotation_deg": "east"}})",
            "rigs.light.environment.rotation_deg", "expected a number");
  rig_error(R"({"environment": "sky.hdr"})", "rigs.light.environment", "expected an object");
  rig_error(R"({"environmnet": {}})", "rigs.light.environmnet",
            "unknown key (expected one of: axes, lights, sh9_radiance, environment)");
}

TEST_F(EnvironmentFiles, the_image_path_follows_the_uri_policy) {
  // One folder up from the scene file: refused unless files outside are allowed.
  const core::EnvironmentImage m = make_map(16, [](const glm::dvec3&) { return glm::dvec3(1); });
  write_map(path("outside.exr"), m);
  fs::create_directories(dir_ / "scenes");
  const std::string file = write_text(
      "scenes/up.scene.json",
      R"({"gltf": "builtin:default", "rigs": {"light": {"environment": {"image": "../outside.exr"}}}})");
  const std::string refused = error_of(file);
  EXPECT_NE(refused.find("rigs.light.environment.image: '../outside.exr': refused: '..' leaves"),
            std::string::npos);
  EXPECT_NE(refused.find("--allow-outside-files"), std::string::npos);
  core::LoadOptions allow;
  allow.allow_outside_files = true;
  auto allowed = core::load_scene_file(file, allow);
  ASSERT_TRUE(allowed.ok()) << allowed.error().message;
  EXPECT_NEAR(core::sh_eval(core::rig_to_sh(allowed->light_rig), {0, 1, 0}).r, 1.0f, 1e-5f);
  // Percent-decoded like a glTF URI; an absolute path and other schemes are refused.
  fs::create_directories(dir_ / "scenes" / "my maps");
  write_map((dir_ / "scenes" / "my maps" / "one.exr").string(), m);
  auto spaced = core::load_scene_file(write_text(
      "scenes/spaced.scene.json",
      R"({"gltf": "builtin:default", "rigs": {"light": {"environment": {"image": "my%20maps/one.exr"}}}})"));
  ASSERT_TRUE(spaced.ok()) << spaced.error().message;
  EXPECT_NE(
      error_of(write_text(
                   "scenes/abs.scene.json",
                   R"({"gltf": "builtin:default", "rigs": {"light": {"environment": {"image": ")" +
                       path("outside.exr") + "\"}}}}"))
          .find("refused: an absolute path"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          write_text(
              "scenes/http.scene.json",
              R"({"gltf": "builtin:default", "rigs": {"light": {"environment": {"image": "https://example.com/sky.hdr"}}}})"))
          .find("URI scheme 'https' is not supported"),
      std::string::npos);
}

// ---- the figures of docs/sh-and-rigs.md -----------------------------------------------------

struct ErrorFigure {
  double mean = 0, max = 0;
  glm::dvec3 worst_normal{0};
};

// Relative error of the SH9 irradiance's luminance against brute force over 1,000 Fibonacci
// normals; printed with the error by angle from the sun when there is one.
ErrorFigure error_figure(const char* name, const core::EnvironmentImage& m, const glm::dvec3* sun) {
  const core::Sh9 amb = ambient_of(project(m));
  const std::vector<glm::dvec3> normals = core::fibonacci_sphere(1000);
  const std::vector<glm::dvec3> brute = core::latlong_irradiance_over_pi(m.view(), normals);
  ErrorFigure f;
  constexpr int kBins = 6;  // 30 degrees each from the sun
  double bin_sum[kBins] = {}, bin_max[kBins] = {};
  int bin_n[kBins] = {};
  std::vector<std::pair<double, size_t>> ranked;
  for (size_t i = 0; i < normals.size(); ++i) {
    const double truth = luminance(brute[i]);
    const double e9 = luminance(glm::dvec3(core::sh_eval(amb, glm::vec3(normals[i]))));
    const double rel = std::abs(e9 - truth) / truth;
    f.mean += rel / normals.size();
    if (rel > f.max) {
      f.max = rel;
      f.worst_normal = normals[i];
    }
    ranked.push_back({rel, i});
    if (sun) {
      const double deg = std::acos(std::clamp(glm::dot(normals[i], *sun), -1.0, 1.0)) * 180 / kPi;
      const int b = std::min(kBins - 1, int(deg / 30));
      bin_sum[b] += rel;
      bin_max[b] = std::max(bin_max[b], rel);
      ++bin_n[b];
    }
  }
  std::printf(
      "[figure] %s %dx%d: SH9 E/pi vs brute force over 1000 normals: mean %.2f %%, max %.2f %%\n",
      name, m.width, m.height, 100 * f.mean, 100 * f.max);
  if (sun) {
    std::printf("[figure]   angle from sun | normals | mean rel. error | max rel. error\n");
    for (int b = 0; b < kBins; ++b) {
      std::printf("[figure]   %3d-%3d deg     | %7d | %13.2f %% | %12.2f %%\n", 30 * b, 30 * b + 30,
                  bin_n[b], bin_n[b] ? 100 * bin_sum[b] / bin_n[b] : 0.0, 100 * bin_max[b]);
    }
    std::sort(ranked.rbegin(), ranked.rend());
    std::printf("[figure]   the 5 worst normals: ");
    for (int k = 0; k < 5; ++k) {
      const size_t i = ranked[k].second;
      std::printf("%.1f %% at %.0f deg from the sun (n.y %.2f)%s", 100 * ranked[k].first,
                  std::acos(std::clamp(glm::dot(normals[i], *sun), -1.0, 1.0)) * 180 / kPi,
                  normals[i].y, k < 4 ? "; " : "\n");
    }
  }
  return f;
}

// The sun of a real map: the luminance-weighted centre of its texels above half the brightest.
glm::dvec3 sun_direction(const core::EnvironmentImage& m) {
  double peak = 0;
  for (size_t i = 0; i < m.rgb.size() / 3; ++i)
    peak = std::max(peak, luminance({m.rgb[3 * i], m.rgb[3 * i + 1], m.rgb[3 * i + 2]}));
  glm::dvec3 sum(0.0);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const float* t = &m.rgb[(size_t(y) * m.width + x) * 3];
      const double l = luminance({t[0], t[1], t[2]});
      if (l > 0.5 * peak) sum += l * core::latlong_texel_direction(x, y, m.width, m.height);
    }
  }
  return glm::normalize(sum);
}

// Where the error sits, as a picture (docs/images/environment_sh9_error.png), written only when
// TWINLIGHT_FIGURE_DIR is set: per map one row, the map (tone-mapped, exposure 1) beside the
// relative error of its SH9 irradiance over normals laid out by the same lat-long mapping
// (128x64 normals; black up to 1 %, red 5 %, yellow 25 %, white 125 %, on a log scale), the
// normal facing the sun ringed in cyan.
void append_error_row(const core::EnvironmentImage& m, const glm::dvec3& sun,
                      std::vector<uint8_t>& rgba) {
  constexpr int kPanelW = 512, kPanelH = 256, kNw = 128, kNh = 64;
  const core::Sh9 amb = ambient_of(project(m));
  std::vector<glm::dvec3> normals;
  for (int y = 0; y < kNh; ++y)
    for (int x = 0; x < kNw; ++x) normals.push_back(core::latlong_texel_direction(x, y, kNw, kNh));
  const std::vector<glm::dvec3> brute = core::latlong_irradiance_over_pi(m.view(), normals);
  auto ramp = [](double e) {
    const double t = std::clamp(std::log(std::max(e, 1e-6) / 0.01) / std::log(5.0), 0.0, 3.0);
    const glm::dvec3 c = t < 1   ? glm::dvec3(t, 0, 0)
                         : t < 2 ? glm::dvec3(1, t - 1, 0)
                                 : glm::dvec3(1, 1, t - 2);
    return c;
  };
  for (int y = 0; y < kPanelH; ++y) {
    for (int x = 0; x < 2 * kPanelW; ++x) {
      glm::dvec3 c;
      if (x < kPanelW) {  // the map, box-filtered to the panel
        const int fx = m.width / kPanelW, fy = m.height / kPanelH;
        c = glm::dvec3(0.0);
        for (int j = 0; j < fy; ++j)
          for (int i = 0; i < fx; ++i) {
            const float* t = &m.rgb[(size_t(y * fy + j) * m.width + x * fx + i) * 3];
            c += glm::dvec3(t[0], t[1], t[2]) / double(fx * fy);
          }
        c = glm::dvec3(core::srgb_oetf(float(std::clamp(c.r, 0.0, 1.0))),
                       core::srgb_oetf(float(std::clamp(c.g, 0.0, 1.0))),
                       core::srgb_oetf(float(std::clamp(c.b, 0.0, 1.0))));
      } else {
        const size_t k = size_t(y * kNh / kPanelH) * kNw + (x - kPanelW) * kNw / kPanelW;
        const double truth = luminance(brute[k]);
        const double e9 = luminance(glm::dvec3(core::sh_eval(amb, glm::vec3(normals[k]))));
        c = ramp(std::abs(e9 - truth) / truth);
        const glm::dvec2 at = core::latlong_uv(sun) * glm::dvec2(kPanelW, kPanelH);
        const double r = glm::length(glm::dvec2(x - kPanelW + 0.5, y + 0.5) - at);
        if (r > 7 && r < 10) c = glm::dvec3(0, 1, 1);
      }
      for (int ch = 0; ch < 3; ++ch) rgba.push_back(uint8_t(std::lround(255 * c[ch])));
      rgba.push_back(255);
    }
  }
}

TEST(Environment, figure_sh9_irradiance_error_against_brute_force) {
  const ErrorFigure no_sun =
      error_figure("generated sky, no sun",
                   make_map(512, [](const glm::dvec3& d) { return sky(d, false); }), nullptr);
  const ErrorFigure with_sun =
      error_figure("generated sky + sun (1 deg radius, 30 deg up)",
                   make_map(512, [](const glm::dvec3& d) { return sky(d, true); }), &kSunDir);
  // The sky alone is smooth: well under Ramamoorthi and Hanrahan's ~1 % on average.
  EXPECT_LT(no_sun.mean, 0.01);
  EXPECT_LT(no_sun.max, 0.05);
  // A sun is a near-delta: its clamped cosine is what SH9 truncates worst (3/32 of its head-on
  // irradiance at the terminator), and that lands where the sky alone lights the surface.
  EXPECT_GT(with_sun.mean, no_sun.mean);
  EXPECT_LT(glm::dot(with_sun.worst_normal, kSunDir), 0.3);

  // The CC0 map of the docs (tests/assets/probes), if present.
  const std::string venice = std::string(TWINLIGHT_ASSETS) + "/probes/venice_sunset_1k.hdr";
  core::Result<core::EnvironmentImage> m = core::read_environment_image(venice);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const glm::dvec3 sun = sun_direction(*m);
  const glm::dvec2 uv = core::latlong_uv(sun);
  std::printf(
      "[figure] venice_sunset_1k: sun toward (%.3f %.3f %.3f), %.1f deg up, texel (%.0f, %.0f)\n",
      sun.x, sun.y, sun.z, std::asin(sun.y) * 180 / kPi, uv.x * m->width, uv.y * m->height);
  const ErrorFigure real = error_figure("venice_sunset_1k.hdr", *m, &sun);
  EXPECT_GT(real.max, 0.0);

  if (const char* dir = std::getenv("TWINLIGHT_FIGURE_DIR")) {
    std::vector<uint8_t> rgba;
    append_error_row(make_map(1024, [](const glm::dvec3& d) { return sky(d, true); }), kSunDir,
                     rgba);
    append_error_row(*m, sun, rgba);
    const std::string out = std::string(dir) + "/environment_sh9_error.png";
    ASSERT_TRUE(core::write_png_rgba8(out, 1024, 512, rgba).ok());
    std::printf("[figure] wrote %s\n", out.c_str());
  }
}

}  // namespace
