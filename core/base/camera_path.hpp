// camera_path.hpp: the scene file's `camera_path` (core/base/scene.hpp CameraPath) evaluated at a
// time: a Catmull-Rom spline through the keys' positions and, separately, their targets, clamped
// to the first and last key outside the keyed times.
#pragma once

#include "core/base/scene.hpp"

namespace twinlight::core {

struct CameraPose {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f};
};

// The pose at `t` seconds. Passes through every key exactly at its time, with a velocity that is
// continuous across keys (C1); a path of 2 keys is the straight line between them at constant
// speed. `path` must have at least one key.
CameraPose camera_path_pose(const CameraPath& path, float t);

// `base` (fov, near, far, up) placed at the path's pose at `t`.
Camera camera_on_path(const CameraPath& path, const Camera& base, float t);

// Frame i of n spread evenly over the path: t0 + (t_end - t0) i / (n - 1), the first frame at the
// first key and the last at the last key; one frame is the first key.
float camera_path_frame_time(const CameraPath& path, int i, int n);

}  // namespace twinlight::core
