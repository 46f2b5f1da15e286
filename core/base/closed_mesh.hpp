// closed_mesh.hpp: whether a mesh bounds a solid, wound outward. Then along any ray from outside,
// the first surface it meets is a front face: a depth map drawn from its front faces alone holds
// the same depth as one drawn from both, for half the triangles (the cascades' casters).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/base/scene.hpp"

namespace twinlight::core {

// Every edge, with vertices matched by their exact positions (a box's faces split its corners
// for their normals), is crossed by as many triangles one way as the other, and every connected
// part of the mesh encloses a positive volume (counter-clockwise seen from outside). Degenerate
// triangles are ignored; an empty mesh is not closed.
bool closed_outward(const Mesh& mesh);

// closed_outward for each of the scene's meshes, computed once per geometry revision (which
// names the meshes) and shared; thread-safe.
std::shared_ptr<const std::vector<uint8_t>> cached_closed_meshes(const Scene& scene);

}  // namespace twinlight::core
