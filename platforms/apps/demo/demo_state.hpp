// demo_state.hpp: what the demo's panel and keys edit, with no GL and no window: the scene (and
// its reload), the flown camera, the rig presets 1-4 and the blend between them over time, the
// light and dark rigs' axis colours and intensities, and the technique toggles. The panel, the
// scripted test run (--script) and the headless path all call these methods, so a test drives the
// code path the panel uses. A frame is core::plan_frame of this state.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/plan/frame_plan.hpp"
#include "core/base/scene.hpp"

namespace twinlight::demo {

enum class RigSide { kLight, kDark };

// One axis light as the panel shows it: a colour and a signed intensity (negative lights are the
// artists' "-y" light); the rig holds color * intensity.
struct AxisEdit {
  glm::vec3 color{1.0f};
  float intensity = 0.0f;
};

// A technique the panel can switch, present only when core plans it (PlanSettings has a switch).
struct Toggle {
  std::string name;  // "volumes", "ssao", "shadows", "drop_shadow"
  bool on = false;
  std::string note;  // e.g. "modern only"
};

inline constexpr double kRigBlendSeconds = 1.0;
inline constexpr int kRigCount = 4;  // core::rig_presets(): day, dusk, night, overcast

class DemoState {
 public:
  explicit DemoState(core::Scene scene);

  const core::Scene& scene() const { return scene_; }
  // A reloaded scene replaces the current one: its rigs replace the edits, its geometry is
  // re-uploaded (the revision moves on), and the flown camera is kept unless it was never moved.
  void replace_scene(core::Scene scene);

  // Rigs: key 1-4 blends from the light rig on screen to preset `index` over kRigBlendSeconds.
  void select_rig(int index, double now_s);
  void update(double now_s);  // advances a blend; at its end the preset becomes the light rig
  int rig_index() const { return rig_index_; }  // -1: the scene's own light rig
  std::string rig_name() const;
  bool blending() const { return blend_target_ != nullptr; }
  float blend_t() const { return blend_t_; }

  // The panel's edits, applied to the rig at once (a running blend is finished first).
  const AxisEdit& axis(RigSide side, int axis) const;
  void set_axis(RigSide side, int axis, const AxisEdit& edit);

  // Techniques: volumes (PlanSettings::volumes), ssao (PlanSettings::ssao, modern only), shadows
  // (PlanSettings::shadows.enabled and legacy_shadow.enabled), drop_shadow.
  const std::vector<Toggle>& toggles() const { return toggles_; }
  bool set_toggle(const std::string& name, bool on);  // false: no such technique
  bool toggle(const std::string& name) const;

  // Camera: the scene's, flown by keys. `move` is (right, up, forward) in metres in camera space;
  // yaw and pitch in radians (pitch kept within +-85 degrees).
  const core::Camera& camera() const { return camera_; }
  void set_camera(const core::Camera& c);
  void fly(const glm::vec3& move, float yaw, float pitch);
  bool camera_moved() const { return camera_moved_; }

  core::PlanSettings plan_settings(int width, int height) const;
  core::FramePlan plan(int width, int height) const;

 private:
  void load_edits_from_rigs();
  void finish_blend();

  core::Scene scene_;
  core::Camera camera_;
  bool camera_moved_ = false;
  int rig_index_ = -1;
  core::RigDesc blend_from_;
  const core::RigDesc* blend_target_ = nullptr;
  int blend_target_index_ = -1;
  double blend_start_s_ = 0.0;
  float blend_t_ = 0.0f;
  std::array<std::array<AxisEdit, 6>, 2> edits_{};
  std::vector<Toggle> toggles_;
};

// The axis names the panel and the script use: +x -x +y -y +z -z (RigDesc::Axis order).
const std::array<const char*, 6>& axis_names();
int axis_from_name(const std::string& name);  // -1 when unknown

// The headless path's builtin camera path: frame i of n swings the scene camera about the
// vertical line through its target, by kOrbitSwingDeg * sin(2 pi i / n) (out to one side, over to
// the other and back over the n frames); frame 0 is the scene camera.
inline constexpr float kOrbitSwingDeg = 35.0f;
core::Camera orbit_camera(const core::Camera& start, int i, int n);

// The headless path's frame i of n: on `path` at core::camera_path_frame_time (the first frame at
// its first key, the last at its last) with `start`'s fov, near, far and up; with no path, the
// builtin orbit about `start`.
core::Camera headless_camera(const core::Camera& start, const core::CameraPath& path, int i, int n);

}  // namespace twinlight::demo
