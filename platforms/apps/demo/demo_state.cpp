// demo_state.cpp: the demo's GL-free editing state (demo_state.hpp).
#include "platforms/apps/demo/demo_state.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/camera_path.hpp"
#include "core/sh/rig_presets.hpp"

namespace twinlight::demo {
namespace {

// color * intensity back to the panel's pair: the intensity carries the largest magnitude and
// the sign, so a negative light shows a positive colour and a negative intensity.
AxisEdit split(const glm::vec3& radiance) {
  const float m = std::max({std::fabs(radiance.r), std::fabs(radiance.g), std::fabs(radiance.b)});
  if (m == 0.0f) return {glm::vec3(1.0f), 0.0f};
  const float sign = (radiance.r + radiance.g + radiance.b) < 0.0f ? -1.0f : 1.0f;
  return {radiance / (sign * m), sign * m};
}

core::RigDesc& rig_of(core::Scene& s, RigSide side) {
  return side == RigSide::kLight ? s.light_rig : s.dark_rig;
}

}  // namespace

const std::array<const char*, 6>& axis_names() {
  static const std::array<const char*, 6> names{"+x", "-x", "+y", "-y", "+z", "-z"};
  return names;
}

int axis_from_name(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == axis_names()[i]) return i;
  }
  return -1;
}

DemoState::DemoState(core::Scene scene) : scene_(std::move(scene)), camera_(scene_.camera) {
  toggles_ = {{"volumes", true, ""},
              {"ssao", true, "modern only"},
              {"shadows", true, ""},
              {"drop_shadow", true, ""}};
  load_edits_from_rigs();
}

void DemoState::replace_scene(core::Scene scene) {
  const uint64_t revision = scene_.geometry_revision;
  scene_ = std::move(scene);
  scene_.geometry_revision = std::max(scene_.geometry_revision, revision + 1);
  if (!camera_moved_) camera_ = scene_.camera;
  rig_index_ = -1;
  blend_target_ = nullptr;
  blend_t_ = 0.0f;
  load_edits_from_rigs();
}

void DemoState::load_edits_from_rigs() {
  for (int a = 0; a < 6; ++a) {
    edits_[0][a] = split(scene_.light_rig.axes[a]);
    edits_[1][a] = split(scene_.dark_rig.axes[a]);
  }
}

void DemoState::finish_blend() {
  if (!blend_target_) return;
  scene_.light_rig = *blend_target_;
  rig_index_ = blend_target_index_;
  blend_target_ = nullptr;
  blend_t_ = 0.0f;
  load_edits_from_rigs();
}

void DemoState::select_rig(int index, double now_s) {
  if (index < 0 || index >= kRigCount) return;
  finish_blend();
  if (index == rig_index_) return;
  blend_target_ = &core::rig_presets()[index].rig;
  blend_target_index_ = index;
  blend_start_s_ = now_s;
  blend_t_ = 0.0f;
}

void DemoState::update(double now_s) {
  if (!blend_target_) return;
  const double x = std::clamp((now_s - blend_start_s_) / kRigBlendSeconds, 0.0, 1.0);
  blend_t_ = static_cast<float>(x * x * (3.0 - 2.0 * x));  // smoothstep: no jolt at either end
  if (x >= 1.0) finish_blend();
}

std::string DemoState::rig_name() const {
  const std::string from = rig_index_ < 0 ? "scene" : core::rig_presets()[rig_index_].name;
  if (!blend_target_) return from;
  return from + " -> " + core::rig_presets()[blend_target_index_].name;
}

const AxisEdit& DemoState::axis(RigSide side, int axis) const {
  return edits_[side == RigSide::kLight ? 0 : 1][std::clamp(axis, 0, 5)];
}

void DemoState::set_axis(RigSide side, int axis, const AxisEdit& edit) {
  if (axis < 0 || axis >= 6) return;
  finish_blend();
  edits_[side == RigSide::kLight ? 0 : 1][axis] = edit;
  rig_of(scene_, side).axes[axis] = edit.color * edit.intensity;
}

bool DemoState::set_toggle(const std::string& name, bool on) {
  for (Toggle& t : toggles_) {
    if (t.name == name) {
      t.on = on;
      return true;
    }
  }
  return false;
}

bool DemoState::toggle(const std::string& name) const {
  for (const Toggle& t : toggles_) {
    if (t.name == name) return t.on;
  }
  return false;
}

void DemoState::set_camera(const core::Camera& c) {
  camera_ = c;
  camera_moved_ = true;
}

void DemoState::fly(const glm::vec3& move, float yaw, float pitch) {
  if (move == glm::vec3(0.0f) && yaw == 0.0f && pitch == 0.0f) return;
  glm::vec3 fwd = camera_.target - camera_.position;
  const float dist = std::max(glm::length(fwd), 1e-3f);
  fwd /= dist;
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  // Yaw about world up, pitch about the camera's right axis, pitch clamped short of the pole.
  float cur_pitch = std::asin(std::clamp(fwd.y, -1.0f, 1.0f));
  const float max_pitch = glm::radians(85.0f);
  const float new_pitch = std::clamp(cur_pitch + pitch, -max_pitch, max_pitch);
  float cur_yaw = std::atan2(fwd.x, -fwd.z) + yaw;
  fwd = {std::cos(new_pitch) * std::sin(cur_yaw), std::sin(new_pitch),
         -std::cos(new_pitch) * std::cos(cur_yaw)};
  const glm::vec3 right = glm::normalize(glm::cross(fwd, up));
  camera_.position += right * move.x + up * move.y + fwd * move.z;
  camera_.target = camera_.position + fwd * dist;
  camera_moved_ = true;
}

core::PlanSettings DemoState::plan_settings(int width, int height) const {
  core::PlanSettings ps;
  ps.width = width;
  ps.height = height;
  ps.volumes = toggle("volumes");
  ps.ssao = toggle("ssao") ? core::SsaoMethod::kVolumetric : core::SsaoMethod::kOff;
  ps.shadows.enabled = toggle("shadows");
  ps.legacy_shadow.enabled = toggle("shadows");
  ps.drop_shadow = toggle("drop_shadow");
  if (blend_target_) ps.light_blend = {blend_target_, blend_t_};
  return ps;
}

core::FramePlan DemoState::plan(int width, int height) const {
  return core::plan_frame(scene_, camera_, plan_settings(width, height));
}

core::Camera orbit_camera(const core::Camera& start, int i, int n) {
  core::Camera c = start;
  if (n <= 0 || i == 0) return c;
  // A swing, not a full turn: the scene's walls stand behind its target.
  const float angle = glm::radians(kOrbitSwingDeg) *
                      std::sin(6.28318530718f * static_cast<float>(i) / static_cast<float>(n));
  const glm::mat4 r = glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f));
  c.position = start.target + glm::vec3(r * glm::vec4(start.position - start.target, 0.0f));
  return c;
}

core::Camera headless_camera(const core::Camera& start, const core::CameraPath& path, int i,
                             int n) {
  if (path.empty()) return orbit_camera(start, i, n);
  return core::camera_on_path(path, start, core::camera_path_frame_time(path, i, n));
}

}  // namespace twinlight::demo
