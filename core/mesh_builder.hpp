// mesh_builder.hpp: closed primitive meshes for scenes made in code. Every mesh is watertight
// (later issues ray-cast inside tests against them) and wound counter-clockwise seen from outside.
#pragma once

#include <glm/glm.hpp>

#include "core/scene.hpp"

namespace core {

Mesh make_box(const glm::vec3& size);                        // centred at the origin, flat normals
// The same box with every face split into cells no longer than max_edge: per-vertex terms (the
// legacy path's volume blend) then follow a field to that resolution.
Mesh make_box_tessellated(const glm::vec3& size, float max_edge);
Mesh make_uv_sphere(float radius, int segments, int rings);  // smooth normals
Mesh make_cylinder(float radius, float height, int segments);  // base at y = 0, along +Y
// Appends `part` transformed by `m` (normals by its inverse transpose) into `into`.
void append_mesh(Mesh& into, const Mesh& part, const glm::mat4& m);
void compute_bounds(Mesh& mesh);

}  // namespace core
