// camera_path.cpp: a cubic Hermite spline with Catmull-Rom tangents over the keys' own times
// (camera_path.hpp).
#include "core/base/camera_path.hpp"

#include <algorithm>

namespace twinlight::core {
namespace {

// The tangents are the neighbours' difference over their time gap, (p[k+1] - p[k-1]) /
// (t[k+1] - t[k-1]): a velocity in metres a second, shared by the two segments that meet at a key,
// so the camera's speed follows the file's times and never jumps at a key. Uniform Catmull-Rom
// would ignore unequal gaps (a jolt where the gaps change) and centripetal would take its knots
// from distances instead of the times the author wrote. At the end keys the tangent is the end
// segment's chord, which makes a 2-key path exactly linear.
//
// Written as the chord plus Hermite corrections, p = a + s (b - a) + h10 e0 + h11 e1, where e is
// how far a scaled tangent departs from the chord: an end key's e is exactly 0, so the 2-key case
// has no rounding beyond the lerp's.
glm::vec3 hermite(const glm::vec3& a, const glm::vec3& b, const glm::vec3& e0, const glm::vec3& e1,
                  float s) {
  const float h10 = s * (1.0f - s) * (1.0f - s);
  const float h11 = s * s * (s - 1.0f);
  return a + s * (b - a) + h10 * e0 + h11 * e1;
}

// Key k's tangent times `dt`, less the segment's chord; 0 at the first and last key.
template <class Get>
glm::vec3 departure(const CameraPath& path, size_t k, float dt, const glm::vec3& chord, Get get) {
  const auto& keys = path.keys;
  if (k == 0 || k + 1 == keys.size()) return glm::vec3(0.0f);
  const glm::vec3 velocity =
      (get(keys[k + 1]) - get(keys[k - 1])) / (keys[k + 1].time - keys[k - 1].time);
  return velocity * dt - chord;
}

}  // namespace

CameraPose camera_path_pose(const CameraPath& path, float t) {
  const auto& keys = path.keys;
  if (keys.size() == 1 || !(t > keys.front().time))
    return {keys.front().position, keys.front().target};
  if (!(t < keys.back().time)) return {keys.back().position, keys.back().target};
  // The segment [k, k + 1] holding t: the last key at or before it.
  const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](float v, const CameraKey& key) { return v < key.time; });
  const size_t k = static_cast<size_t>(after - keys.begin()) - 1;
  const CameraKey& a = keys[k];
  const CameraKey& b = keys[k + 1];
  const float dt = b.time - a.time;
  const float s = (t - a.time) / dt;
  const auto spline = [&](auto get) {
    const glm::vec3 chord = get(b) - get(a);
    return hermite(get(a), get(b), departure(path, k, dt, chord, get),
                   departure(path, k + 1, dt, chord, get), s);
  };
  return {spline([](const CameraKey& key) { return key.position; }),
          spline([](const CameraKey& key) { return key.target; })};
}

Camera camera_on_path(const CameraPath& path, const Camera& base, float t) {
  const CameraPose pose = camera_path_pose(path, t);
  Camera c = base;
  c.position = pose.position;
  c.target = pose.target;
  return c;
}

float camera_path_frame_time(const CameraPath& path, int i, int n) {
  const float t0 = path.keys.front().time;
  const float t1 = path.keys.back().time;
  if (n <= 1) return t0;
  // Weighted, not t0 + (t1 - t0) s, so that the last frame is the last key's time exactly.
  const float s = static_cast<float>(i) / static_cast<float>(n - 1);
  return (1.0f - s) * t0 + s * t1;
}

}  // namespace twinlight::core
