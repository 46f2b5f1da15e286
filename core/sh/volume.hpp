// volume.hpp: the ambient volumes' blend toward the dark rig, as a closed form on the CPU. The
// modern volume pass (shaders/volume.frag) evaluates the same formula per pixel; the legacy path
// uses this function per vertex; the tests use it as ground truth.
//
//   x = |unit(p)|           sphere: p in the volume's unit ball (local space / radius)
//   x = |ball(unit(p))|     box: p in the unit cube [-1, 1]^3, mapped onto the unit ball by the
//                           cube-to-sphere map below, so the falloff is smooth up to the faces
//   blend = clamp((1 - x) / (1 - falloff_start), 0, 1)
//   overlaps: 1 - (1 - a)(1 - b) ...
//
// The cube-to-sphere map (x' = x sqrt(1 - y^2/2 - z^2/2 + y^2 z^2 / 3), and cyclically) takes
// each face of the cube onto the sphere and the centre to the centre; a point outside the cube is
// outside the volume.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

// Volume space -> world: the unit ball / unit cube [-1, 1]^3 to the placed volume (size / 2).
glm::mat4 volume_to_world(const Volume& v);
// The same, enlarged by scale_bias: where the proxy geometry is drawn.
glm::mat4 volume_proxy_to_world(const Volume& v);
glm::vec3 cube_to_ball(const glm::vec3& c);
// x of the header: the point's normalised radius in the volume, >1 outside (box: 2 outside).
float volume_radius(const Volume& v, const glm::mat4& world_to_volume, const glm::vec3& p_world);
// The same for a point `u` already in the volume's unit ball / cube.
float volume_radius_unit(const Volume& v, const glm::vec3& u);
float volume_falloff(float radius, float falloff_start);
float volume_blend(const Volume& v, const glm::vec3& p_world);
float volumes_blend(const std::vector<Volume>& volumes, const glm::vec3& p_world);

}  // namespace twinlight::core
