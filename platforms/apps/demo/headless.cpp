// headless.cpp: the demo's camera path to PNGs and a contact sheet (headless.hpp).
#include "platforms/apps/demo/headless.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "platforms/context/session.hpp"
#include "platforms/apps/demo/contact_sheet.hpp"
#include "platforms/apps/demo/demo_state.hpp"

namespace twinlight::demo {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void progress(int done, int total) {
  constexpr int kWidth = 30;
  const int filled = total ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '-').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace

core::Result<HeadlessResult> run_headless(const HeadlessDesc& d) {
  if (d.frames < 1 || d.frames > 10000) return core::bad_input("--frames must be 1..10000");
  auto scene = core::load_scene(d.scene, core::LoadOptions{d.allow_outside_files});
  if (!scene) return scene.error();
  auto session = platform::open_session({d.backend, d.platform, d.width, d.height});
  if (!session) return session.error();
  std::error_code ec;
  std::filesystem::create_directories(d.out_dir, ec);
  if (ec) return core::bad_input(d.out_dir + ": cannot create: " + ec.message());

  DemoState state(std::move(*scene));
  state.set_toggle("ssao", d.ssao);
  const core::Camera start = state.camera();
  const core::CameraPath& path = state.scene().camera_path;
  const bool tty = isatty(2) == 1;
  HeadlessResult out;
  out.reason = session->reason;
  out.camera_path_keys = static_cast<int>(path.keys.size());
  constexpr int kSheetFrames = 64;
  const int sheet_step = (d.frames + kSheetFrames - 1) / kSheetFrames;
  std::vector<core::Frame> frames;
  std::vector<int> labels;
  std::vector<double> frame_ms, plan_ms;
  for (int i = 0; i < d.frames; ++i) {
    state.set_camera(headless_camera(start, path, i, d.frames));
    const auto t0 = std::chrono::steady_clock::now();
    const core::FramePlan plan = state.plan(d.width, d.height);
    plan_ms.push_back(ms_since(t0));
    auto frame = session->backend->render(plan, core::FrameRequest{});
    if (!frame) return frame.error();
    frame_ms.push_back(ms_since(t0));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    const std::string path = (std::filesystem::path(d.out_dir) / name).string();
    if (auto r = core::write_png_rgba8(path, frame->width, frame->height, frame->color); !r)
      return r.error();
    out.frame_files.push_back(path);
    if (i % sheet_step == 0) {  // the sheet holds at most kSheetFrames, evenly spaced
      frames.push_back(std::move(*frame));
      labels.push_back(i);
    }
    if (tty) progress(i + 1, d.frames);
  }
  out.contact_sheet = (std::filesystem::path(d.out_dir) / "contact_sheet.png").string();
  if (auto r = write_contact_sheet(frames, labels, ContactSheetDesc{}, out.contact_sheet); !r)
    return r.error();
  out.median_frame_ms = median(frame_ms);
  out.median_plan_ms = median(plan_ms);
  return out;
}

}  // namespace twinlight::demo
