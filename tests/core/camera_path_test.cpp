// The camera path's evaluation (core/base/camera_path.hpp): it passes through every key at its
// time, is continuous with a continuous velocity across keys, a 2-key path is the straight line,
// the ends clamp, and the headless frames are spread from the first key's time to the last's.
#include "core/base/camera_path.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

using namespace twinlight;  // core::

namespace {

// Uneven gaps (2 s, 0.5 s, 3 s) and a turn at every key, so that a tangent that ignored the times
// or a segment picked off by one would show.
core::CameraPath four_keys() {
  core::CameraPath p;
  p.keys = {{{0.0f, 1.0f, 5.0f}, {0.0f, 1.0f, 0.0f}, 1.0f},
            {{4.0f, 2.0f, 3.0f}, {0.5f, 0.8f, 0.0f}, 3.0f},
            {{5.0f, 1.5f, -1.0f}, {1.0f, 1.2f, -0.5f}, 3.5f},
            {{-2.0f, 3.0f, -4.0f}, {0.0f, 0.5f, -1.0f}, 6.5f}};
  return p;
}

glm::vec3 position_at(const core::CameraPath& p, double t) {
  return core::camera_path_pose(p, static_cast<float>(t)).position;
}

TEST(CameraPath, passes_through_every_key_exactly_at_its_time) {
  const core::CameraPath p = four_keys();
  for (const core::CameraKey& k : p.keys) {
    const core::CameraPose pose = core::camera_path_pose(p, k.time);
    EXPECT_EQ(pose.position, k.position) << "t = " << k.time;
    EXPECT_EQ(pose.target, k.target) << "t = " << k.time;
  }
  // Between keys it is somewhere else (it does not stand still at a key).
  EXPECT_GT(glm::length(position_at(p, 2.0) - p.keys[0].position), 0.5f);
}

TEST(CameraPath, a_two_key_path_is_the_straight_line_at_constant_speed) {
  core::CameraPath p;
  p.keys = {{{1.0f, 2.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 2.0f},
            {{5.0f, -2.0f, 11.0f}, {2.0f, 4.0f, -6.0f}, 4.0f}};
  const core::CameraPose mid = core::camera_path_pose(p, 3.0f);
  EXPECT_EQ(mid.position, glm::vec3(3.0f, 0.0f, 7.0f));
  EXPECT_EQ(mid.target, glm::vec3(1.0f, 2.0f, -3.0f));
  for (int i = 0; i <= 16; ++i) {
    const float s = static_cast<float>(i) / 16.0f;
    const core::CameraPose pose = core::camera_path_pose(p, 2.0f + 2.0f * s);
    const glm::vec3 line = p.keys[0].position + s * (p.keys[1].position - p.keys[0].position);
    EXPECT_LE(glm::length(pose.position - line), 1e-6f) << "s = " << s;
  }
}

TEST(CameraPath, position_and_velocity_are_continuous_at_every_key) {
  const core::CameraPath p = four_keys();
  const double h = 1e-3;
  for (size_t k = 1; k + 1 < p.keys.size(); ++k) {
    const double t = p.keys[k].time;
    const glm::vec3 at = p.keys[k].position;
    // Second-order one-sided differences from each side: equal when the velocity is continuous,
    // and equal to the Catmull-Rom tangent over the neighbours' times.
    const glm::vec3 left =
        (3.0f * at - 4.0f * position_at(p, t - h) + position_at(p, t - 2 * h)) / float(2 * h);
    const glm::vec3 right =
        (-3.0f * at + 4.0f * position_at(p, t + h) - position_at(p, t + 2 * h)) / float(2 * h);
    const glm::vec3 tangent = (p.keys[k + 1].position - p.keys[k - 1].position) /
                              (p.keys[k + 1].time - p.keys[k - 1].time);
    std::printf("key %zu: left %.4f %.4f %.4f right %.4f %.4f %.4f tangent %.4f %.4f %.4f\n", k,
                left.x, left.y, left.z, right.x, right.y, right.z, tangent.x, tangent.y, tangent.z);
    EXPECT_LE(glm::length(left - right), 0.01f * glm::length(tangent)) << "key " << k;
    EXPECT_LE(glm::length(right - tangent), 0.01f * glm::length(tangent)) << "key " << k;
  }
  // No jump anywhere: small steps make small moves (the largest speed here is under 20 m/s).
  for (double t = 0.9; t < 6.6; t += 1e-3)
    ASSERT_LE(glm::length(position_at(p, t + 1e-3) - position_at(p, t)), 0.02f) << "t = " << t;
}

TEST(CameraPath, outside_the_keyed_times_it_holds_the_end_keys) {
  const core::CameraPath p = four_keys();
  EXPECT_EQ(core::camera_path_pose(p, 0.0f).position, p.keys.front().position);
  EXPECT_EQ(core::camera_path_pose(p, -1e30f).target, p.keys.front().target);
  EXPECT_EQ(core::camera_path_pose(p, 7.0f).position, p.keys.back().position);
  EXPECT_EQ(core::camera_path_pose(p, 1e30f).target, p.keys.back().target);
}

TEST(CameraPath, frames_run_from_the_first_key_to_the_last) {
  const core::CameraPath p = four_keys();
  EXPECT_EQ(core::camera_path_frame_time(p, 0, 12), 1.0f);
  EXPECT_EQ(core::camera_path_frame_time(p, 11, 12), 6.5f);
  EXPECT_FLOAT_EQ(core::camera_path_frame_time(p, 1, 12), 1.5f);
  EXPECT_EQ(core::camera_path_frame_time(p, 0, 1), 1.0f);  // one frame: the first key
  // 0, 2, 5 over 6 frames: frame 2 lands exactly on the middle key.
  core::CameraPath q;
  q.keys = {
      {{0, 0, 1}, {0, 0, 0}, 0.0f}, {{1, 0, 1}, {0, 0, 0}, 2.0f}, {{2, 0, 1}, {0, 0, 0}, 5.0f}};
  EXPECT_EQ(core::camera_path_frame_time(q, 2, 6), 2.0f);
}

TEST(CameraPath, camera_on_path_keeps_the_other_fields_of_the_camera) {
  const core::CameraPath p = four_keys();
  core::Camera base;
  base.up = {0.0f, 0.0f, 1.0f};
  base.fov_y_deg = 35.0f;
  base.near = 0.3f;
  base.far = 42.0f;
  const core::Camera c = core::camera_on_path(p, base, 3.0f);
  EXPECT_EQ(c.position, p.keys[1].position);
  EXPECT_EQ(c.target, p.keys[1].target);
  EXPECT_EQ(c.up, base.up);
  EXPECT_EQ(c.fov_y_deg, 35.0f);
  EXPECT_EQ(c.near, 0.3f);
  EXPECT_EQ(c.far, 42.0f);
}

}  // namespace
