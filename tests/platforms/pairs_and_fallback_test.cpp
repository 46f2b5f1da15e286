// Every backend on every platform, the `auto` choice and its fallback, and the command line's
// errors: one line, exit 2 for bad input, 3 without GL.
#include <algorithm>
#include <cstdlib>

#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;

struct Pair {
  const char* backend;
  const char* platform;
};

class AllPairs : public ::testing::TestWithParam<Pair> {};

TEST_P(AllPairs, renders_default_scene_with_every_aov_and_no_gl_error) {
  const Pair p = GetParam();
  platform::Session s = open_or_fail(p.backend, p.platform, 160, 120);
  ASSERT_TRUE(s.backend);
  EXPECT_EQ(s.backend->name(), p.backend);
  EXPECT_NE(s.reason.find(p.platform == std::string("egl") ? "EGL" : "OSMesa"), std::string::npos)
      << s.reason;
  const core::Frame f = render_or_fail(s, plan_for(default_scene(), 160, 120),
                                       {"ambient", "direct", "normal", "depth"});
  ASSERT_EQ(f.color.size(), 160u * 120u * 4u);
  size_t lit = 0;
  for (size_t i = 0; i < f.color.size(); i += 4)
    lit += f.color[i] + f.color[i + 1] + f.color[i + 2] > 60;
  std::printf("%s/%s: %zu of %d pixels lit\n", p.backend, p.platform, lit, 160 * 120);
  EXPECT_GT(lit, 160u * 120u / 2);  // the scene fills most of the frame below the horizon
  for (const char* a : {"ambient", "direct", "normal", "depth"}) EXPECT_TRUE(f.aovs.count(*core::parse_aov(a))) << a;
}

INSTANTIATE_TEST_SUITE_P(Platforms, AllPairs,
                         ::testing::Values(Pair{"modern", "egl"}, Pair{"modern", "osmesa"},
                                           Pair{"legacy", "egl"}, Pair{"legacy", "osmesa"}),
                         [](const auto& info) {
                           return std::string(info.param.backend) + "_on_" + info.param.platform;
                         });

TEST(Auto, takes_modern_on_egl_when_a_core_context_exists) {
  platform::Session s = open_or_fail("auto", "auto", 64, 64);
  ASSERT_TRUE(s.backend);
  EXPECT_EQ(s.backend->name(), "modern");
  EXPECT_NE(s.reason.find("EGL"), std::string::npos) << s.reason;
}

TEST(Auto, falls_back_to_legacy_on_osmesa_when_egl_is_unavailable_and_says_why) {
  setenv("TWINLIGHT_DISABLE_EGL", "1", 1);
  auto s = platform::open_session({platform::BackendChoice::kAuto, platform::PlatformChoice::kAuto, 64, 64});
  unsetenv("TWINLIGHT_DISABLE_EGL");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->backend->name(), "legacy");
  EXPECT_NE(s->reason.find("OSMesa"), std::string::npos) << s->reason;
  EXPECT_NE(s->reason.find("TWINLIGHT_DISABLE_EGL"), std::string::npos) << s->reason;
  std::printf("fallback reason: %s\n", s->reason.c_str());
}

TEST(Auto, modern_without_egl_runs_on_osmesa_core) {
  setenv("TWINLIGHT_DISABLE_EGL", "1", 1);
  auto s = platform::open_session({platform::BackendChoice::kModern, platform::PlatformChoice::kAuto, 64, 64});
  unsetenv("TWINLIGHT_DISABLE_EGL");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NE(s->reason.find("OSMesa, 4.5 core"), std::string::npos) << s->reason;
}

TEST(Auto, platform_comes_from_the_environment_variable) {
  setenv("TWINLIGHT_PLATFORM", "osmesa", 1);
  auto s = platform::open_session({platform::BackendChoice::kModern, platform::PlatformChoice::kAuto, 64, 64});
  unsetenv("TWINLIGHT_PLATFORM");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NE(s->reason.find("OSMesa"), std::string::npos) << s->reason;
}

TEST(Auto, egl_forced_but_disabled_is_exit_3_no_gl) {
  setenv("TWINLIGHT_DISABLE_EGL", "1", 1);
  auto s = platform::open_session({platform::BackendChoice::kModern, platform::PlatformChoice::kEgl, 64, 64});
  unsetenv("TWINLIGHT_DISABLE_EGL");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, core::ErrorKind::kNoGl);
}

TEST(Cli, render_prints_the_backend_and_why_and_writes_the_png) {
  std::string out;
  const std::string png = std::string(TWINLIGHT_OUT) + "/cli_auto.png";
  EXPECT_EQ(
      run_cli("render --scene builtin:default --backend auto --size 96x64 --out " + png, &out), 0)
      << out;
  EXPECT_NE(out.find("backend modern on EGL"), std::string::npos) << out;
  EXPECT_NE(out.find("auto: a 4.5 core context was available"), std::string::npos) << out;
  EXPECT_EQ(
      run_cli("render --backend auto --size 96x64 --out " + png, &out, "TWINLIGHT_DISABLE_EGL=1"),
      0)
      << out;
  EXPECT_NE(out.find("backend legacy on OSMesa"), std::string::npos) << out;
}

struct BadInput {
  const char* args;
  int code;
  const char* message;
  const char* env = "";
};

// Names the case in ctest's listing instead of printing its bytes.
void PrintTo(const BadInput& b, std::ostream* os) {
  *os << b.args;
}

class CliErrors : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliErrors, exit_with_one_line_naming_the_problem) {
  std::string out;
  const BadInput b = GetParam();
  const int code = run_cli(b.args, &out, b.env);
  std::printf("twinlight %s -> exit %d: %s", b.args, code, out.c_str());
  EXPECT_EQ(code, b.code);
  EXPECT_NE(out.find(b.message), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << "not one line: " << out;
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliErrors,
    ::testing::Values(
        BadInput{"render --size 100000x5", 2, "--size"},
        BadInput{"render --size 0x480", 2, "--size"},
        BadInput{"render --size banana", 2, "expected WIDTHxHEIGHT"},
        BadInput{"render --scene /nonexistent/room.gltf", 2, "/nonexistent/room.gltf"},
        BadInput{"render --scene builtin:nope", 2, "builtin:nope"},
        BadInput{"render --aov sparkle", 2, "sparkle"},
        BadInput{"render --backend vulkan", 2, "vulkan"},
        BadInput{"render --platform wayland", 2, "wayland"},
        BadInput{"render --ssao sideways", 2, "expected vo, vo_plain, points, horizon or off"},
        BadInput{"render --frobnicate", 2, "frobnicate"},
        BadInput{"render --backend modern --size 64x48 --shadow-filter fuzzy", 2,
                 "--shadow-filter 'fuzzy': expected grid or rotated"},
        BadInput{"render --backend legacy --size 64x48 --shadow-filter grid", 2,
                 "the shadow mask is the modern backend's"},
        BadInput{"bench --backend modern --size 64x48 --shadow-compare --shadow-filter grid", 2,
                 "--shadow-compare times both filters"},
        BadInput{"render --backend modern --size 64x48 --submission batched", 2,
                 "--submission 'batched': expected multi-draw or per-draw"},
        BadInput{"render --backend legacy --size 64x48 --submission per-draw", 2,
                 "--submission per-draw: the modern backend's"},
        BadInput{"bench --backend modern --size 64x48 --shadow-compare --submission per-draw", 2,
                 "--ssao-compare and --shadow-compare time the default submission"},
        BadInput{"render --backend modern --size 64x48 --occlusion zbuffer", 2,
                 "--occlusion 'zbuffer': expected auto, queries, hiz or off"},
        BadInput{"render --backend legacy --size 64x48 --occlusion hiz", 2,
                 "--occlusion hiz: the modern backend's"},
        BadInput{"render --backend modern --size 64x48 --occlusion hiz --submission per-draw", 2,
                 "--occlusion hiz writes the multi-draw commands: not with --submission per-draw"},
        BadInput{"bench --backend modern --size 64x48 --ssao-compare --occlusion off", 2,
                 "--ssao-compare and --shadow-compare time the default culling"},
        BadInput{"demo --headless --legacy-batching off", 2, "the demo always batches"},
        BadInput{"demo --headless --legacy-one-pass off", 2, "the demo lights in one pass"},
        BadInput{"render --legacy-one-pass sometimes", 2, "--legacy-one-pass"},
        BadInput{"render --size 4294967297x1", 2, "each side must be 1..16384"},
        BadInput{"render --size 320x-4294967056", 2, "expected WIDTHxHEIGHT"},
        BadInput{"render --size 4294967616x240", 2, "each side must be 1..16384"},
        BadInput{"bench --ssao-connect nan", 2, "--ssao-connect"},
        BadInput{"bench --truth-samples 0", 2, "--truth-samples must be 1..4096"},
        BadInput{"render --ssao horizon --aov ao_reference", 2, "not horizon's"},
        BadInput{"render --out /tmp", 2, "is a folder"},
        BadInput{"render --aov depth --aov-dir /dev/null", 2, "is not a folder"},
        BadInput{"render --scene " TWINLIGHT_TEST_SCENES "/ortho_camera.gltf --camera Top", 2,
                 "camera 'Top' (orthographic) skipped: only perspective cameras are supported"},
        // A frame larger than the memory left to the process: refused before a context exists.
        BadInput{"render --size 8192x8192", 2, "modern frame needs about 14.8 GB of memory",
                 "prlimit --data=2000000000"},
        BadInput{"render --backend legacy --size 8192x8192", 2,
                 "legacy frame needs about 6.0 GB of memory", "prlimit --data=2000000000"},
        BadInput{"bench --size 8192x8192", 2, "frame needs about", "prlimit --data=2000000000"},
        BadInput{"sh --normal 0,0,0", 2, "--normal"},
        BadInput{"sh --normal 1,nan,0", 2, "--normal"},
        BadInput{"render --backend modern --platform egl", 3, "EGL", "TWINLIGHT_DISABLE_EGL=1"}),
    [](const auto& info) { return "case" + std::to_string(info.index); });

}  // namespace

namespace {

using testing_gl::run_cli;

// bench opens its session (and says which) before it knows the backend refuses the flag.
TEST(Cli, bench_takes_submission_on_modern_and_refuses_it_on_legacy) {
  std::string out;
  EXPECT_EQ(run_cli("bench --backend legacy --size 64x48 --frames 1 --submission multi-draw", &out),
            2);
  EXPECT_NE(out.find("--submission multi-draw: the modern backend's"), std::string::npos) << out;
  EXPECT_EQ(run_cli("bench --backend null --size 64x48 --frames 1 --submission per-draw", &out), 0)
      << out;
  EXPECT_NE(out.find("\"submission\": \"per-draw\""), std::string::npos) << out;
  // The default culling is auto: none for builtin:default's 9 draws; for the 100-block town's
  // 2,884 Hi-Z, or the queries per draw, as Hi-Z writes multi-draw commands.
  EXPECT_NE(out.find("\"occlusion\": \"off\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"occlusion_asked\": \"auto\""), std::string::npos) << out;
  const std::string town = " --scene 'builtin:town?blocks=100&seed=1' --size 640x480";
  EXPECT_EQ(run_cli("bench --backend null --frames 1 --submission per-draw" + town,
                    &out),
            0)
      << out;
  EXPECT_NE(out.find("\"occlusion\": \"queries\""), std::string::npos) << out;
  EXPECT_EQ(run_cli("bench --backend null --frames 1" + town, &out), 0) << out;
  EXPECT_NE(out.find("\"occlusion\": \"hiz\""), std::string::npos) << out;
}

// The legacy main in one pass: the plan's choice on a town and on builtin:default (whose volume's
// draws keep the two passes after it), and none with the flag off.
TEST(Cli, bench_says_whether_the_legacy_main_was_lit_in_one_pass) {
  std::string out;
  const std::string town = " --scene 'builtin:town?blocks=4&seed=1' --size 64x48 --frames 1";
  EXPECT_EQ(run_cli("bench --backend legacy" + town, &out), 0) << out;
  EXPECT_NE(out.find("\"legacy_one_pass\": true"), std::string::npos) << out;
  EXPECT_EQ(run_cli("bench --backend legacy --legacy-one-pass off" + town, &out), 0) << out;
  EXPECT_NE(out.find("\"legacy_one_pass\": false"), std::string::npos) << out;
  EXPECT_EQ(run_cli("bench --backend legacy --size 64x48 --frames 1", &out), 0) << out;
  EXPECT_NE(out.find("\"legacy_one_pass\": true"), std::string::npos) << out;
}

TEST(Cli, scene_file_renders_on_both_backends) {
  const std::string scene = std::string(TWINLIGHT_TEST_SCENES) + "/dusk.scene.json";
  for (const char* b : {"modern", "legacy"}) {
    std::string out;
    const std::string png = std::string(TWINLIGHT_OUT) + "/dusk_" + b + ".png";
    EXPECT_EQ(
        run_cli("render --scene " + scene + " --backend " + b + " --size 160x120 --out " + png,
                &out),
        0)
        << out;
  }
}

TEST(Cli, sh_prints_the_rig_ambient_of_the_scene_file_per_normal) {
  // dusk's light rig: +y 0.3 (r), a light from +y of 0.2, and -y -0.08. Up: (0.3 + 0.2) * 17/16
  // head-on, plus the -y light's tail of 1/16: 0.53125 - 0.005 = 0.52625.
  std::string out;
  const std::string scene = std::string(TWINLIGHT_TEST_SCENES) + "/dusk.scene.json";
  ASSERT_EQ(run_cli("sh --scene " + scene + " --rig light --normal 0,2,0 --normal 0,-1,0", &out), 0)
      << out;
  float x, y, z, r, g, bl, r2;
  ASSERT_EQ(
      std::sscanf(out.c_str(), "%f %f %f %f %f %f\n%*f %*f %*f %f", &x, &y, &z, &r, &g, &bl, &r2),
      7)
      << out;
  std::printf("%s", out.c_str());
  EXPECT_FLOAT_EQ(y, 1.0f);  // the normal is normalised
  EXPECT_NEAR(r, 0.52625f, 1e-5f);
  EXPECT_NEAR(r2, 0.5f * 0.0625f - 0.08f * 1.0625f, 1e-5f);  // down: the lobe tail minus -y head-on
}

}  // namespace
