// mesh_builder.hpp: closed primitive meshes for scenes made in code. Every mesh is watertight
// (tests ray-cast against them) and wound counter-clockwise seen from outside.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

Mesh make_box(const glm::vec3& size);  // centred at the origin, flat normals
// The same box with every face split into cells no longer than max_edge: per-vertex terms (the
// legacy path's volume blend) then follow a field to that resolution.
Mesh make_box_tessellated(const glm::vec3& size, float max_edge);
// A closed slab between heights y0 < y1 over the grid of increasing lines xs x zs, every face cut
// along the same lines: cells of any size side by side with no T-junction (no crack between a
// fine patch and its coarse surroundings).
Mesh make_grid_slab(const std::vector<float>& xs, const std::vector<float>& zs, float y0, float y1);
Mesh make_uv_sphere(float radius, int segments, int rings);    // smooth normals
Mesh make_cylinder(float radius, float height, int segments);  // base at y = 0, along +Y
// Appends `part` transformed by `m` (normals by its inverse transpose) into `into`.
void append_mesh(Mesh& into, const Mesh& part, const glm::mat4& m);
void compute_bounds(Mesh& mesh);

}  // namespace twinlight::core
