// The demo: the real window under Xvfb (started here on a free display, killed after; a missing
// Xvfb FAILS the test), a backend switch, a rig edit and a rig blend through the code path the
// panel uses, each screenshot compared with a headless render of the same view; the headless
// path's determinism; the GL-free state and the scene-file watch.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "core/scene_io/image_io.hpp"
#include "core/sh/rig_presets.hpp"
#include "core/sh/sh.hpp"
#include "gl_test_support.hpp"
#include "platforms/apps/demo/demo_script.hpp"
#include "platforms/apps/demo/demo_state.hpp"
#include "platforms/apps/demo/scene_watch.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;
using namespace testing_gl;
using demo::AxisEdit;
using demo::DemoState;
using demo::RigSide;

// An Xvfb on a display it picks itself (-displayfd), killed by its pid in the destructor.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) {
      error_ = "pipe failed";
      return;
    }
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1024x768x24", "-nolisten",
             "tcp", "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    std::string digits;
    pollfd p{fds[0], POLLIN, 0};
    while (poll(&p, 1, 15000) > 0) {
      char c = 0;
      if (read(fds[0], &c, 1) != 1 || c == '\n') break;
      digits += c;
    }
    close(fds[0]);
    if (digits.empty()) {
      int status = 0;
      const bool exited = waitpid(pid_, &status, WNOHANG) == pid_;
      error_ = exited && WIFEXITED(status) && WEXITSTATUS(status) == 127
                   ? "Xvfb is not installed (Debian package xvfb; run setup.sh)"
                   : "Xvfb did not report a display within 15 s";
      return;
    }
    display_ = ":" + digits;
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }
  const std::string& error() const { return error_; }

 private:
  pid_t pid_ = -1;
  std::string display_, error_;
};

struct Diff {
  double rms = 0.0;   // in 8-bit steps
  double psnr = 0.0;  // dB, peak 255; +inf when identical
  int max_steps = 0;  // largest channel difference in 8-bit steps
  size_t differing = 0;
};

// A screenshot PNG against a frame's RGBA8 colour, RGB only.
Diff compare_png(const std::string& png, const std::vector<uint8_t>& rgba, int w, int h) {
  Diff d;
  int pw = 0, ph = 0;
  auto img = core::read_image_float(png, &pw, &ph);
  if (!img) {
    ADD_FAILURE() << png << ": " << img.error().message;
    d.max_steps = 255;
    return d;
  }
  EXPECT_EQ(pw, w);
  EXPECT_EQ(ph, h);
  if (pw != w || ph != h) {
    d.max_steps = 255;
    return d;
  }
  double sum = 0.0;
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) {
      const int a = static_cast<int>(std::lround(img->data[p * img->channels + c] * 255.0f));
      const int e = std::abs(a - rgba[p * 4 + c]);
      sum += double(e) * e;
      d.max_steps = std::max(d.max_steps, e);
      differs |= e != 0;
    }
    d.differing += differs;
  }
  d.rms = std::sqrt(sum / (3.0 * w * h));
  d.psnr = d.rms == 0.0 ? INFINITY : 20.0 * std::log10(255.0 / d.rms);
  return d;
}

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

constexpr int kW = 320, kH = 240;

TEST(Demo, WindowUnderXvfbShowsTheHeadlessPixels) {
  Xvfb x;
  ASSERT_TRUE(x.error().empty()) << x.error();
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "demo_window";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto f = [&](const char* name) { return (dir / name).string(); };
  // Every state change below is what a key or a panel widget does (demo_script.hpp).
  const std::string script =
      "wait 3; panel off; shot " + f("modern.png") + "; backend tab; wait 3; shot " +
      f("legacy.png") + "; axis light +y 1 0.3 0.2 2.5; shot " + f("legacy_edit.png") +
      "; backend modern; wait 2; shot " + f("modern_edit.png") + "; rig 2; wait 40; shot " +
      f("modern_dusk.png") + "; rig 3; wait 15; shot " + f("modern_half.png") +
      "; panel on; wait 2; shot " + f("panel.png") +
      "; backend legacy; wait 20; backend modern; wait 20";
  std::string log;
  const int rc = run_cli("demo --backend modern --size " + std::to_string(kW) + "x" +
                             std::to_string(kH) + " --script \"" + script + "\"",
                         &log, "DISPLAY=" + x.display());
  std::printf("%s", log.c_str());
  ASSERT_EQ(rc, 0) << log;
  // The frame-time summary the demo prints for each backend it drew.
  EXPECT_NE(log.find("twinlight: demo modern:"), std::string::npos);
  EXPECT_NE(log.find("twinlight: demo legacy:"), std::string::npos);

  // The same views rendered headless, in this process, from the same DemoState calls.
  DemoState state(default_scene());
  const core::Frame m0 = [&] {
    platform::Session s = open_or_fail("modern", "egl", kW, kH);
    return render_or_fail(s, state.plan(kW, kH), {});
  }();
  platform::Session legacy = open_or_fail("legacy", "osmesa", kW, kH);
  const core::Frame l0 = render_or_fail(legacy, state.plan(kW, kH), {});
  state.set_axis(RigSide::kLight, 2, AxisEdit{{1.0f, 0.3f, 0.2f}, 2.5f});
  const core::Frame l1 = render_or_fail(legacy, state.plan(kW, kH), {});
  legacy = {};
  platform::Session modern = open_or_fail("modern", "egl", kW, kH);
  const core::Frame m1 = render_or_fail(modern, state.plan(kW, kH), {});
  state.select_rig(1, 0.0);
  state.update(2.0);
  const core::Frame m_dusk = render_or_fail(modern, state.plan(kW, kH), {});
  state.select_rig(2, 10.0);
  state.update(10.5);
  EXPECT_NEAR(state.blend_t(), 0.5f, 1e-5f);
  const core::Frame m_half = render_or_fail(modern, state.plan(kW, kH), {});

  struct Case {
    const char* shot;
    const core::Frame* ref;
  } cases[] = {{"modern.png", &m0},          {"legacy.png", &l0},
               {"legacy_edit.png", &l1},     {"modern_edit.png", &m1},
               {"modern_dusk.png", &m_dusk}, {"modern_half.png", &m_half}};
  for (const Case& c : cases) {
    const Diff d = compare_png(f(c.shot), c.ref->color, kW, kH);
    std::printf(
        "[demo] window %-16s vs headless: PSNR %.1f dB, RMS %.4f steps, max %d steps, %zu px "
        "differ\n",
        c.shot, d.psnr, d.rms, d.max_steps, d.differing);
    EXPECT_LE(d.max_steps, 1) << c.shot;
    EXPECT_GE(d.psnr, 60.0) << c.shot;
  }
  // The edit changed the picture in the frame it was made (the shot is that frame), and the
  // blend and the panel show.
  const Diff edit = compare_png(f("legacy_edit.png"), l0.color, kW, kH);
  std::printf("[demo] rig edit: %zu px changed, RMS %.1f steps\n", edit.differing, edit.rms);
  EXPECT_GT(edit.rms, 5.0);
  const Diff half = compare_png(f("modern_half.png"), m_dusk.color, kW, kH);
  EXPECT_GT(half.rms, 1.0);
  const Diff panel = compare_png(f("panel.png"), m_half.color, kW, kH);
  std::printf("[demo] panel: %zu px differ from the bare frame\n", panel.differing);
  EXPECT_GT(panel.differing, 5000u);
}

TEST(Demo, HeadlessPathIsDeterministic) {
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "demo_headless";
  fs::remove_all(dir);
  for (const std::string backend : {"modern", "legacy"}) {
    std::string files[2][5];
    for (int run = 0; run < 2; ++run) {
      const fs::path out = dir / (backend + std::to_string(run));
      std::string log;
      const int rc = run_cli("demo --headless --frames 4 --size 160x120 --backend " + backend +
                                 " --out-dir " + out.string(),
                             &log);
      std::printf("%s", log.c_str());
      ASSERT_EQ(rc, 0) << log;
      for (int i = 0; i < 4; ++i)
        files[run][i] = read_bytes((out / ("frame_000" + std::to_string(i) + ".png")).string());
      files[run][4] = read_bytes((out / "contact_sheet.png").string());
    }
    size_t bytes = 0;
    for (int i = 0; i < 5; ++i) {
      ASSERT_FALSE(files[0][i].empty()) << backend << " file " << i;
      EXPECT_EQ(files[0][i], files[1][i]) << backend << " file " << i << " differs between runs";
      bytes += files[0][i].size();
    }
    EXPECT_NE(files[0][0], files[0][1]) << "the camera path does not move";
    EXPECT_NE(files[0][1], files[0][3]) << "the swing does not reach both sides";
    std::printf("[demo] %s headless: 4 frames + contact sheet, %zu bytes, identical over 2 runs\n",
                backend.c_str(), bytes);
  }
}

TEST(Demo, StateEditsReachThePlan) {
  DemoState state(default_scene());
  const core::FramePlan before = state.plan(64, 48);
  // A negative +y light of intensity -1.5 (the panel's signed intensity).
  state.set_axis(RigSide::kLight, 2, AxisEdit{{1.0f, 1.0f, 1.0f}, -1.5f});
  EXPECT_EQ(state.scene().light_rig.axes[2], glm::vec3(-1.5f));
  EXPECT_FLOAT_EQ(state.axis(RigSide::kLight, 2).intensity, -1.5f);
  const core::FramePlan after = state.plan(64, 48);
  EXPECT_LT(after.light_sh_view[0].r, before.light_sh_view[0].r);
  // Dark rig edits reach the dark SH.
  state.set_axis(RigSide::kDark, 0, AxisEdit{{0.0f, 0.0f, 1.0f}, 2.0f});
  EXPECT_NE(state.plan(64, 48).dark_sh_view[0].b, after.dark_sh_view[0].b);
  // Key 3 blends to the night preset over kRigBlendSeconds with a smoothstep.
  state.select_rig(2, 1.0);
  state.update(1.25);
  EXPECT_TRUE(state.blending());
  EXPECT_NEAR(state.blend_t(), 0.15625f, 1e-6f);  // 3x^2 - 2x^3 at x = 0.25
  EXPECT_EQ(state.plan_settings(64, 48).light_blend.target, &core::rig_presets()[2].rig);
  state.update(2.5);
  EXPECT_FALSE(state.blending());
  EXPECT_EQ(state.rig_index(), 2);
  EXPECT_EQ(state.scene().light_rig.axes[2], core::rig_presets()[2].rig.axes[2]);
  // Toggles exist only for techniques core plans.
  EXPECT_TRUE(state.set_toggle("volumes", false));
  EXPECT_FALSE(state.plan_settings(64, 48).volumes);
  EXPECT_FALSE(state.set_toggle("no_such_technique", true));
  // The swing starts at the scene camera and keeps its distance to the target.
  const core::Camera c = state.camera();
  const core::Camera o = demo::orbit_camera(c, 3, 12);
  EXPECT_EQ(demo::orbit_camera(c, 0, 12).position, c.position);
  EXPECT_NEAR(glm::length(o.position - o.target), glm::length(c.position - c.target), 1e-4f);
  // A bad script is an error before any window opens.
  EXPECT_FALSE(demo::parse_script("wait x").ok());
  EXPECT_FALSE(demo::parse_script("axis light +w 1 1 1 1").ok());
  EXPECT_EQ(demo::parse_script("wait 2; shot a.png\nquit")->size(), 3u);
}

TEST(Demo, SceneFileIsReloadedWhenItChanges) {
  const fs::path dir = fs::path(TWINLIGHT_OUT) / "demo_watch";
  fs::create_directories(dir);
  const fs::path file = dir / "watched.scene.json";
  fs::copy_file(fs::path(TWINLIGHT_TEST_SCENES) / "dusk.scene.json", file,
                fs::copy_options::overwrite_existing);
  const std::string original = read_bytes(file.string());
  demo::SceneWatch watch(file.string(), 0.0);
  ASSERT_TRUE(watch.watching());
  EXPECT_FALSE(watch.poll(1.0).has_value());
  // A changed exposure (same key, new value; the size changes too, so no mtime granularity issue).
  std::string changed = original;
  const std::regex exposure("\"exposure\"\\s*:\\s*[0-9.]+");
  ASSERT_TRUE(std::regex_search(changed, exposure)) << "dusk.scene.json has no exposure";
  changed = std::regex_replace(changed, exposure, "\"exposure\": 0.123456");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << changed;
  auto reloaded = watch.poll(2.0);
  ASSERT_TRUE(reloaded.has_value()) << watch.last_error();
  EXPECT_FLOAT_EQ(reloaded->settings.exposure, 0.123456f);
  // A broken file keeps the old scene and reports the error.
  std::ofstream(file, std::ios::binary | std::ios::trunc) << changed << "{";
  EXPECT_FALSE(watch.poll(3.0).has_value());
  EXPECT_FALSE(watch.last_error().empty());
  std::printf("[demo] reloads %d, error on a broken file: %s\n", watch.reloads(),
              watch.last_error().c_str());
  EXPECT_EQ(watch.reloads(), 1);
}

}  // namespace
