// mesh_builder.hpp: closed primitive meshes for scenes made in code. Every mesh is watertight
// (later issues ray-cast inside tests against them) and wound counter-clockwise seen from outside.
#pragma once

#include <glm/glm.hpp>

#include "core/scene.hpp"

namespace core {

Mesh make_box(const glm::vec3& size);                        // centred at the origin, flat normals
Mesh make_uv_sphere(float radius, int segments, int rings);  // smooth normals
Mesh make_cylinder(float radius, float height, int segments);  // base at y = 0, along +Y
// Appends `part` transformed by `m` (normals by its inverse transpose) into `into`.
void append_mesh(Mesh& into, const Mesh& part, const glm::mat4& m);
void compute_bounds(Mesh& mesh);

}  // namespace core
