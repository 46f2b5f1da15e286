#include "core/base/culling.hpp"

#include <algorithm>
#include <cmath>

// The loops below are written for GCC's vectoriser: no branch, no aliasing, planes hoisted.
// target_clones builds each of them for AVX-512, AVX2 and baseline x86-64, picked at load time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(__SANITIZE_ADDRESS__)
#define TL_CULL_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define TL_CULL_CLONES
#endif

namespace twinlight::core {

void BoundsSoA::clear() {
  for (auto* v : {&cx, &cy, &cz, &radius, &area, &min_x, &min_y, &min_z, &max_x, &max_y, &max_z})
    v->clear();
}

void BoundsSoA::reserve(size_t n) {
  for (auto* v : {&cx, &cy, &cz, &radius, &area, &min_x, &min_y, &min_z, &max_x, &max_y, &max_z})
    v->reserve(n);
}

void BoundsSoA::push(const Bounds& b) {
  const glm::vec3 c = b.center();
  cx.push_back(c.x);
  cy.push_back(c.y);
  cz.push_back(c.z);
  radius.push_back(0.5f * glm::length(b.max - b.min));
  const glm::vec3 e = b.max - b.min;
  area.push_back(2.0f * (e.x * e.y + e.y * e.z + e.z * e.x));
  min_x.push_back(b.min.x);
  min_y.push_back(b.min.y);
  min_z.push_back(b.min.z);
  max_x.push_back(b.max.x);
  max_y.push_back(b.max.y);
  max_z.push_back(b.max.z);
}

void BoundsSoA::resize(size_t n) {
  for (auto* v : {&cx, &cy, &cz, &radius, &area, &min_x, &min_y, &min_z, &max_x, &max_y, &max_z})
    v->resize(n);
}

void BoundsSoA::set(size_t i, const Bounds& w) {
  const glm::vec3 c = 0.5f * (w.min + w.max), e = w.max - w.min;
  cx[i] = c.x;
  cy[i] = c.y;
  cz[i] = c.z;
  radius[i] = 0.5f * std::sqrt(glm::dot(e, e));
  area[i] = 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
  min_x[i] = w.min.x;
  min_y[i] = w.min.y;
  min_z[i] = w.min.z;
  max_x[i] = w.max.x;
  max_y[i] = w.max.y;
  max_z[i] = w.max.z;
}

BoundsSoA object_bounds(const Scene& scene) {
  // Written in place (no push_back): this runs for every object every frame.
  const size_t n = scene.objects.size();
  BoundsSoA b;
  b.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Object& o = scene.objects[i];
    b.set(i, transform_bounds(scene.meshes[o.mesh].bounds, o.world));
  }
  return b;
}

Frustum frustum_from_matrix(const glm::mat4& m, bool without_near) {
  // Gribb-Hartmann: rows of the matrix combined; left, right, bottom, top, far, near.
  const glm::mat4 t = glm::transpose(m);
  const glm::vec4 rows[6] = {t[3] + t[0], t[3] - t[0], t[3] + t[1],
                             t[3] - t[1], t[3] - t[2], t[3] + t[2]};
  Frustum f;
  for (int i = 0; i < (without_near ? 5 : 6); ++i) {
    const float len = glm::length(glm::vec3(rows[i]));
    f.planes[f.count++] = rows[i] / len;
  }
  return f;
}

namespace {

TL_CULL_CLONES
void sphere_plane(const float* __restrict cx, const float* __restrict cy,
                  const float* __restrict cz, const float* __restrict r, size_t n, float a, float b,
                  float c, float d, uint8_t* __restrict keep) {
  for (size_t i = 0; i < n; ++i) {
    const float dist = a * cx[i] + b * cy[i] + c * cz[i] + d + r[i];
    keep[i] &= uint8_t(dist >= 0.0f);
  }
}

TL_CULL_CLONES
void box_plane(const float* __restrict x0, const float* __restrict y0, const float* __restrict z0,
               const float* __restrict x1, const float* __restrict y1, const float* __restrict z1,
               size_t n, float a, float b, float c, float d, uint8_t* __restrict keep) {
  // The corner furthest along the plane's normal (the "p-vertex"): chosen per axis by the
  // normal's sign, which is the same for every object, so it is chosen once, outside the loop.
  const float* px = a >= 0 ? x1 : x0;
  const float* py = b >= 0 ? y1 : y0;
  const float* pz = c >= 0 ? z1 : z0;
  for (size_t i = 0; i < n; ++i) {
    const float dist = a * px[i] + b * py[i] + c * pz[i] + d;
    keep[i] &= uint8_t(dist >= 0.0f);
  }
}

size_t count_kept(const uint8_t* keep, size_t n) {
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) k += keep[i];
  return k;
}

}  // namespace

// Plane by plane over all objects: each pass streams the arrays once with 4 constants in
// registers. (Object by object with an inner plane loop vectorises worse: the planes spill.)
// Blocks of 4096 keep the arrays in L1/L2 across the planes.
namespace {

// Blocks of the arrays, and each plane over a block (see above).
template <class PlaneTest>
void per_block_and_plane(size_t n, const Frustum& f, PlaneTest test) {
  constexpr size_t kBlock = 4096;
  for (size_t s = 0; s < n; s += kBlock) {
    const size_t m = std::min(kBlock, n - s);
    for (int p = 0; p < f.count; ++p) test(s, m, f.planes[p]);
  }
}

}  // namespace

size_t cull_spheres(const BoundsSoA& b, const Frustum& f, uint8_t* keep) {
  per_block_and_plane(b.size(), f, [&](size_t s, size_t m, const glm::vec4& q) {
    sphere_plane(&b.cx[s], &b.cy[s], &b.cz[s], &b.radius[s], m, q.x, q.y, q.z, q.w, keep + s);
  });
  return count_kept(keep, b.size());
}

size_t cull_boxes(const BoundsSoA& b, const Frustum& f, uint8_t* keep) {
  const size_t n = b.size();
  per_block_and_plane(n, f, [&](size_t s, size_t m, const glm::vec4& q) {
    box_plane(&b.min_x[s], &b.min_y[s], &b.min_z[s], &b.max_x[s], &b.max_y[s], &b.max_z[s], m, q.x,
              q.y, q.z, q.w, keep + s);
  });
  return count_kept(keep, n);
}

size_t cull_small_ortho(const BoundsSoA& b, float unit, float min_size, uint8_t* keep) {
  const float min_radius = 0.5f * min_size * unit;
  const float* r = b.radius.data();
  const size_t n = b.size();
  for (size_t i = 0; i < n; ++i) keep[i] &= uint8_t(r[i] >= min_radius);
  return count_kept(keep, n);
}

size_t cull_small_perspective(const BoundsSoA& b, const glm::vec3& eye, float pixels_per_unit,
                              float min_px, uint8_t* keep) {
  // diameter_px = 2 r ppu / dist >= min_px  <=>  (2 r ppu)^2 >= (min_px dist)^2; a camera inside
  // the sphere keeps it (dist < r).
  const size_t n = b.size();
  const float k = 2.0f * pixels_per_unit;
  for (size_t i = 0; i < n; ++i) {
    const float dx = b.cx[i] - eye.x, dy = b.cy[i] - eye.y, dz = b.cz[i] - eye.z;
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float r = b.radius[i];
    const float big = (k * r) * (k * r) - min_px * min_px * d2;
    keep[i] &= uint8_t(big >= 0.0f || d2 <= r * r);
  }
  return count_kept(keep, n);
}

}  // namespace twinlight::core
