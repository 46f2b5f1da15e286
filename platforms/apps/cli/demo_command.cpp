// twinlight demo: the low-spec demo. In a window (GLFW + Dear ImGui, platforms/apps/demo/demo_window)
// or, with --headless, a camera path to numbered PNGs and a contact sheet
// (platforms/apps/demo/headless).
#include <cstdio>
#include <string>

#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/apps/demo/demo_window.hpp"
#include "platforms/apps/demo/headless.hpp"

namespace twinlight::cli {
namespace {

struct DemoOptions : SessionOptions {
  bool headless = false;
  int frames = 24;
  std::string out_dir = "demo_out";
  std::string script;
};

int run_demo(const DemoOptions& o) {
  auto desc = parse_session(o);
  if (!desc) return report(desc.error());
  if (desc->backend == platform::BackendChoice::kNull)
    return report(core::bad_input("--backend null: the demo shows pictures; use modern or legacy"));
  const auto size = std::make_pair(desc->width, desc->height);
  auto ssao = parse_ssao(o.ssao, core::SsaoMethod::kVolumetric);
  if (!ssao) return report(ssao.error());
  if (*ssao != core::SsaoMethod::kOff && *ssao != core::SsaoMethod::kVolumetric)
    return report(core::bad_input("--ssao: the demo's toggle is the talk's vo (or off)"));
  if (o.legacy_batching != "on")
    return report(core::bad_input(
        "--legacy-batching " + o.legacy_batching +
        ": the demo always batches; compare with render or bench --legacy-batching off"));
  if (o.legacy_one_pass != "on")
    return report(core::bad_input(
        "--legacy-one-pass " + o.legacy_one_pass +
        ": the demo lights in one pass where it can; compare with render or bench "
        "--legacy-one-pass off"));
  if (o.headless) {
    demo::HeadlessDesc d;
    d.scene = o.scene;
    d.backend = desc->backend;
    d.platform = desc->platform;
    d.width = size.first;
    d.height = size.second;
    d.frames = o.frames;
    d.out_dir = o.out_dir;
    d.allow_outside_files = o.allow_outside_files;
    d.ssao = *ssao == core::SsaoMethod::kVolumetric;
    auto r = demo::run_headless(d);
    if (!r) return report(r.error());
    std::printf("twinlight: backend %s\n", r->reason.c_str());
    const std::string along =
        r->camera_path_keys > 0
            ? "the scene's camera_path (" + std::to_string(r->camera_path_keys) + " keys)"
            : std::string("the builtin orbit");
    std::printf(
        "twinlight: demo wrote %zu frames along %s and %s; median frame %.1f ms (plan %.2f ms)\n",
        r->frame_files.size(), along.c_str(), r->contact_sheet.c_str(), r->median_frame_ms,
        r->median_plan_ms);
    return 0;
  }
  demo::WindowDesc d;
  d.scene = o.scene;
  d.backend = desc->backend;
  d.platform = desc->platform;
  d.width = size.first;
  d.height = size.second;
  d.script = o.script;
  d.allow_outside_files = o.allow_outside_files;
  d.ssao = *ssao == core::SsaoMethod::kVolumetric;
  auto r = demo::run_window(d);
  if (!r) return report(r.error());
  return 0;
}

}  // namespace

void add_demo_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "a window: fly, Tab switches backend, 1-4 rigs, a panel edits the rigs");
  add_session_options(cmd, *o);
  cmd->add_flag("--headless", o->headless,
                "no window: the scene's camera_path (else the builtin orbit) to PNGs and a contact "
                "sheet");
  cmd->add_option("--frames", o->frames, "--headless: frames on the path")->capture_default_str();
  cmd->add_option("--out-dir", o->out_dir, "--headless: folder for frame_NNNN.png")
      ->capture_default_str();
  cmd->add_option("--script", o->script,
                  "scripted input, ';'-separated: wait N, backend B, rig K, axis ..., shot F");
  cmd->callback([o, exit_code] { *exit_code = run_demo(*o); });
}

}  // namespace twinlight::cli
