// culling.hpp: which objects a view can see, laid out for speed. Bounds are kept as structure
// of arrays (sphere centre x, y, z and radius; box min and max per axis), and each test is a
// branch-free loop over objects with the planes held in registers, which GCC vectorises
// (culling.cpp is built at -O3; 8 lanes with AVX2/AVX-512 where the CPU has them, SSE2
// otherwise). A test writes one byte per object (1 kept, 0 culled) so that tests chain.
// Contribution culling: a sphere whose projected diameter is below a size in pixels (or in
// texels of a shadow cascade) is skipped.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/scene.hpp"

namespace twinlight::core {

struct BoundsSoA {
  std::vector<float> cx, cy, cz, radius;                        // bounding spheres
  std::vector<float> area;  // the boxes' surface areas (DrawItem::occluder)
  std::vector<float> min_x, min_y, min_z, max_x, max_y, max_z;  // axis-aligned boxes
  size_t size() const { return cx.size(); }
  void clear();
  void reserve(size_t n);
  void push(const Bounds& world_box);  // its sphere is the box's circumscribed sphere
  void resize(size_t n);
  void set(size_t i, const Bounds& world_box);  // entry i of arrays already resized
};

// The world bounds of every object of a scene (mesh bounds through the object's matrix).
BoundsSoA object_bounds(const Scene& scene);

// Up to 8 planes n.x + d >= 0 inside; normals need not be unit for the box test, but the sphere
// test compares against the radius, so they are normalised.
struct Frustum {
  glm::vec4 planes[8];
  int count = 0;
};
// The 6 planes of a clip-space matrix (GL z in [-1, 1]); without_near drops the near plane (a
// shadow cascade keeps every caster between it and the sun: pancaking).
Frustum frustum_from_matrix(const glm::mat4& clip_from_world, bool without_near = false);

// keep[i] &= sphere i intersects the frustum. Returns how many stay kept.
size_t cull_spheres(const BoundsSoA& b, const Frustum& f, uint8_t* keep);
// keep[i] &= box i intersects the frustum (the box's nearest corner to each plane is tested).
size_t cull_boxes(const BoundsSoA& b, const Frustum& f, uint8_t* keep);
// keep[i] &= the sphere's diameter covers at least min_size units of `unit` metres (an ortho
// view: a cascade's texel).
size_t cull_small_ortho(const BoundsSoA& b, float unit, float min_size, uint8_t* keep);
// keep[i] &= the sphere's projected diameter, seen from `eye` by a perspective of
// `pixels_per_unit` (pixels per unit of tan: height / (2 tan(fov / 2))), covers >= min_px.
size_t cull_small_perspective(const BoundsSoA& b, const glm::vec3& eye, float pixels_per_unit,
                              float min_px, uint8_t* keep);

}  // namespace twinlight::core
