// twinlight render: one frame of a scene to a PNG and, with --aov, float EXRs.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/reference/ao_truth.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/scene_io/image_io.hpp"
#include "core/scene_io/scene_loader.hpp"
#include "core/reference/shadow_truth.hpp"
#include "platforms/apps/cli/commands.hpp"
#include "platforms/apps/cli/common.hpp"
#include "platforms/context/session.hpp"

namespace twinlight::cli {
namespace {

struct RenderOptions : SessionOptions {
  std::string out = "twinlight.png";
  std::string aovs;
  std::string aov_dir = ".";
  std::string camera;
  std::string shadow_filter;
  std::string submission;
  std::string occlusion;
};

core::Status ensure_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) return core::bad_input(path + ": cannot create its folder: " + ec.message());
  return {};
}

// --camera NAME: the scene's glTF camera of that name (the first, if several share it).
core::Result<core::Camera> pick_camera(const core::Scene& scene, const std::string& name) {
  std::string known;
  for (const auto& [n, cam] : scene.cameras) {
    if (n == name) return cam;
    known += (known.empty() ? "" : ", ") + n;
  }
  // A camera the loader skipped has a note that says why: give that, not "no such camera".
  for (const std::string& note : scene.notes) {
    if (note.rfind("camera '" + name + "'", 0) == 0)
      return core::bad_input("--camera " + name + ": " + scene.source + ": " + note);
  }
  return core::bad_input("--camera " + name + ": " + scene.source +
                         " has no camera of that name (" +
                         (known.empty() ? "it has no cameras" : "known: " + known) + ")");
}

int run_render(const RenderOptions& o) {
  auto desc = parse_session(o);
  if (!desc) return report(desc.error());
  auto aovs = parse_aovs(o.aovs);
  if (!aovs) return report(aovs.error());
  auto scene = core::load_scene(o.scene, core::LoadOptions{o.allow_outside_files});
  if (!scene) return report(scene.error());
  auto ssao = parse_ssao(o.ssao, scene->settings.ssao_method);
  if (!ssao) return report(ssao.error());
  if (aovs->has(core::AovId::kAoReference) && *ssao != core::SsaoMethod::kVolumetric &&
      *ssao != core::SsaoMethod::kVolumetricPlain)
    return report(core::bad_input(
        "--aov ao_reference: the dense reference is the line integrals' (--ssao vo or vo_plain), "
        "not " + std::string(core::ssao_method_name(*ssao)) + "'s"));
  // Every output place is checked before anything is drawn or written.
  if (std::filesystem::is_directory(o.out))
    return report(core::bad_input("--out " + o.out + ": is a folder, not a PNG file"));
  if (!aovs->empty() && std::filesystem::exists(o.aov_dir) &&
      !std::filesystem::is_directory(o.aov_dir))
    return report(core::bad_input("--aov-dir " + o.aov_dir + ": exists and is not a folder"));
  if (!o.camera.empty()) {
    auto cam = pick_camera(*scene, o.camera);
    if (!cam) return report(cam.error());
    scene->camera = *cam;
  }
  auto session = platform::open_session(*desc);
  if (!session) return report(session.error());
  auto filter = parse_shadow_filter(o.shadow_filter, session->backend->kind());
  if (!filter) return report(filter.error());
  auto submission = parse_submission(o.submission, session->backend->kind());
  if (!submission) return report(submission.error());
  auto occlusion = parse_occlusion(o.occlusion, session->backend->kind(), *submission);
  if (!occlusion) return report(occlusion.error());
  std::printf("twinlight: backend %s\n", session->reason.c_str());

  core::PlanSettings ps;
  ps.width = desc->width;
  ps.height = desc->height;
  ps.ssao = *ssao;
  ps.ssao_reference = aovs->has(core::AovId::kAoReference);
  ps.shadows.filter = *filter;
  ps.submission = *submission;
  ps.occlusion = *occlusion;
  ps.target = core::plan_target(session->backend->kind());
  apply_session_plan_options(o, ps);
  const core::FramePlan plan = core::plan_frame(*scene, scene->camera, ps);
  // ao_truth is no backend's: it is ray-cast on the CPU (core/reference/ao_truth.hpp) over the depth AOV.
  const bool truth = aovs->has(core::AovId::kAoTruth);
  // shadow_reference is no backend's either: rays toward the sun on the CPU (core/reference/shadow_truth).
  const bool shadow_truth = aovs->has(core::AovId::kShadowReference);
  core::FrameRequest req;
  req.aovs = *aovs - core::AovSet{core::AovId::kAoTruth, core::AovId::kShadowReference};
  if (truth) req.aovs.add(core::AovId::kDepth);
  auto frame = session->backend->render(plan, req);
  if (!frame) return report(frame.error());
  if (truth)
    frame->aovs[core::AovId::kAoTruth] = core::ao_truth(
        *scene, plan, frame->aovs.at(core::AovId::kDepth), scene->settings.ssao_radius);
  if (shadow_truth)
    frame->aovs[core::AovId::kShadowReference] = core::shadow_reference(*scene, plan).visibility;

  if (auto r = ensure_parent(o.out); !r) return report(r.error());
  if (auto r = core::write_png_rgba8(o.out, frame->width, frame->height, frame->color); !r)
    return report(r.error());
  std::printf("twinlight: wrote %s (%dx%d)\n", o.out.c_str(), frame->width, frame->height);
  for (const auto& [id, aov] : frame->aovs) {
    const std::string name(core::aov_name(id));
    const std::string path = (std::filesystem::path(o.aov_dir) / (name + ".exr")).string();
    if (auto r = ensure_parent(path); !r) return report(r.error());
    if (auto r = core::write_exr(path, frame->width, frame->height, aov); !r)
      return report(r.error());
    std::printf("twinlight: wrote %s\n", path.c_str());
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "render one frame to a PNG (and AOVs to EXR)");
  add_session_options(cmd, *o);
  cmd->add_option("--out", o->out, "colour PNG")->capture_default_str();
  cmd->add_option("--aov", o->aovs, "comma-separated AOVs: ambient,direct,normal,depth,...");
  cmd->add_option("--aov-dir", o->aov_dir, "folder for NAME.exr")->capture_default_str();
  cmd->add_option("--camera", o->camera, "a glTF camera by name");
  add_shadow_filter_option(cmd, o->shadow_filter);
  add_submission_option(cmd, o->submission);
  add_occlusion_option(cmd, o->occlusion);
  cmd->callback([o, exit_code] { *exit_code = run_render(*o); });
}

}  // namespace twinlight::cli
