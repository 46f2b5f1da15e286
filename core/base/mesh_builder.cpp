#include "core/base/mesh_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace twinlight::core {
namespace {

// The quad a b c d (counter-clockwise seen from outside; c = b + d - a), split into cells no
// longer than max_edge a side.
void add_quad(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 /*c*/, glm::vec3 d, glm::vec3 n,
              float max_edge = 1e30f) {
  const glm::vec3 u = b - a, v = d - a;
  const int nu = std::max(1, int(std::ceil(glm::length(u) / max_edge - 1e-4f)));
  const int nv = std::max(1, int(std::ceil(glm::length(v) / max_edge - 1e-4f)));
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      m.positions.push_back(a + u * (float(i) / nu) + v * (float(j) / nv));
      m.normals.push_back(n);
    }
  }
  const uint32_t row = nu + 1;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const uint32_t p = base + j * row + i;
      m.indices.insert(m.indices.end(), {p, p + 1, p + row + 1, p, p + row + 1, p + row});
    }
  }
}

}  // namespace

void compute_bounds(Mesh& mesh) {
  if (mesh.positions.empty()) {
    mesh.bounds = Bounds{};
    return;
  }
  mesh.bounds.min = mesh.bounds.max = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) {
    mesh.bounds.min = glm::min(mesh.bounds.min, p);
    mesh.bounds.max = glm::max(mesh.bounds.max, p);
  }
}

Mesh make_box(const glm::vec3& size) {
  return make_box_tessellated(size, 1e30f);
}

Mesh make_box_tessellated(const glm::vec3& size, float max_edge) {
  const glm::vec3 h = 0.5f * size;
  Mesh m;
  m.name = "box";
  // +X, -X, +Y, -Y, +Z, -Z; each quad counter-clockwise seen from outside.
  add_quad(m, {h.x, -h.y, h.z}, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z}, {h.x, h.y, h.z}, {1, 0, 0},
           max_edge);
  add_quad(m, {-h.x, -h.y, -h.z}, {-h.x, -h.y, h.z}, {-h.x, h.y, h.z}, {-h.x, h.y, -h.z},
           {-1, 0, 0}, max_edge);
  add_quad(m, {-h.x, h.y, h.z}, {h.x, h.y, h.z}, {h.x, h.y, -h.z}, {-h.x, h.y, -h.z}, {0, 1, 0},
           max_edge);
  add_quad(m, {-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, -h.y, h.z}, {-h.x, -h.y, h.z},
           {0, -1, 0}, max_edge);
  add_quad(m, {-h.x, -h.y, h.z}, {h.x, -h.y, h.z}, {h.x, h.y, h.z}, {-h.x, h.y, h.z}, {0, 0, 1},
           max_edge);
  add_quad(m, {h.x, -h.y, -h.z}, {-h.x, -h.y, -h.z}, {-h.x, h.y, -h.z}, {h.x, h.y, -h.z},
           {0, 0, -1}, max_edge);
  compute_bounds(m);
  return m;
}

Mesh make_uv_sphere(float radius, int segments, int rings) {
  Mesh m;
  m.name = "sphere";
  for (int r = 0; r <= rings; ++r) {
    const float theta = std::numbers::pi_v<float> * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * s / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
    }
  }
  const uint32_t row = segments + 1;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = r * row + s, b = a + row;
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (r != rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  compute_bounds(m);
  return m;
}

Mesh make_cylinder(float radius, float height, int segments) {
  Mesh m;
  m.name = "cylinder";
  const float step = 2.0f * std::numbers::pi_v<float> / segments;
  for (int s = 0; s <= segments; ++s) {  // side: smooth normals
    const glm::vec3 n(std::cos(s * step), 0.0f, -std::sin(s * step));
    m.positions.push_back(radius * n);
    m.normals.push_back(n);
    m.positions.push_back(radius * n + glm::vec3(0, height, 0));
    m.normals.push_back(n);
  }
  for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
    const uint32_t a = 2 * s;
    m.indices.insert(m.indices.end(), {a, a + 2, a + 3, a, a + 3, a + 1});
  }
  for (int cap = 0; cap < 2; ++cap) {  // caps: flat normals, a fan around a centre vertex
    const float y = cap ? height : 0.0f;
    const glm::vec3 n(0, cap ? 1.0f : -1.0f, 0);
    const uint32_t centre = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({0, y, 0});
    m.normals.push_back(n);
    for (int s = 0; s <= segments; ++s) {
      m.positions.push_back({radius * std::cos(s * step), y, -radius * std::sin(s * step)});
      m.normals.push_back(n);
    }
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      if (cap)
        m.indices.insert(m.indices.end(), {centre, centre + 1 + s, centre + 2 + s});
      else
        m.indices.insert(m.indices.end(), {centre, centre + 2 + s, centre + 1 + s});
    }
  }
  compute_bounds(m);
  return m;
}

Mesh make_grid_slab(const std::vector<float>& xs, const std::vector<float>& zs, float y0,
                    float y1) {
  Mesh m;
  m.name = "slab";
  const float x0 = xs.front(), x1 = xs.back(), z0 = zs.front(), z1 = zs.back();
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    for (size_t j = 0; j + 1 < zs.size(); ++j) {
      const float a = xs[i], b = xs[i + 1], c = zs[j], d = zs[j + 1];
      add_quad(m, {a, y1, d}, {b, y1, d}, {b, y1, c}, {a, y1, c}, {0, 1, 0});   // top
      add_quad(m, {a, y0, c}, {b, y0, c}, {b, y0, d}, {a, y0, d}, {0, -1, 0});  // bottom
    }
  }
  for (size_t j = 0; j + 1 < zs.size(); ++j) {
    const float c = zs[j], d = zs[j + 1];
    add_quad(m, {x1, y0, d}, {x1, y0, c}, {x1, y1, c}, {x1, y1, d}, {1, 0, 0});
    add_quad(m, {x0, y0, c}, {x0, y0, d}, {x0, y1, d}, {x0, y1, c}, {-1, 0, 0});
  }
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const float a = xs[i], b = xs[i + 1];
    add_quad(m, {a, y0, z1}, {b, y0, z1}, {b, y1, z1}, {a, y1, z1}, {0, 0, 1});
    add_quad(m, {b, y0, z0}, {a, y0, z0}, {a, y1, z0}, {b, y1, z0}, {0, 0, -1});
  }
  compute_bounds(m);
  return m;
}

void append_mesh(Mesh& into, const Mesh& part, const glm::mat4& m) {
  const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(m)));
  const uint32_t base = static_cast<uint32_t>(into.positions.size());
  for (size_t i = 0; i < part.positions.size(); ++i) {
    into.positions.push_back(glm::vec3(m * glm::vec4(part.positions[i], 1.0f)));
    into.normals.push_back(glm::normalize(nm * part.normals[i]));
  }
  for (uint32_t idx : part.indices) into.indices.push_back(base + idx);
  compute_bounds(into);
}

}  // namespace twinlight::core
