#include "core/scene_io/gltf_primitive.hpp"

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/scene_io/gltf_accessors.hpp"

namespace twinlight::core {
namespace {

std::string str(size_t n) {
  return std::to_string(n);
}

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

template <class Vec>
std::vector<Vec> as_vectors(const std::vector<float>& f) {
  constexpr size_t n = sizeof(Vec) / sizeof(float);
  std::vector<Vec> out(f.size() / n);
  for (size_t i = 0; i < out.size(); ++i) {
    for (size_t c = 0; c < n; ++c) out[i][static_cast<int>(c)] = f[i * n + c];
  }
  return out;
}

void check_triangles(const std::vector<uint32_t>& indices, size_t vertex_count,
                     const std::string& what) {
  if (indices.size() % 3 != 0) {
    gltf_fail(what + ": " + str(indices.size()) + " indices do not make whole triangles");
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertex_count) {
      gltf_fail(what + ": index " + str(i) + " is " + std::to_string(indices[i]) +
                ", out of range for " + str(vertex_count) + " vertices");
    }
  }
}

void normalize_normals(std::vector<glm::vec3>& normals, const std::string& what) {
  for (size_t i = 0; i < normals.size(); ++i) {
    float len = glm::length(normals[i]);
    if (!(len > 1e-20f)) gltf_fail(what + " element " + str(i) + " has zero length");
    normals[i] /= len;
  }
}

// Un-indexes the triangles (positions and uvs alike) and gives each its face normal, for
// primitives without NORMAL.
void make_flat_normals(Mesh& mesh) {
  std::vector<glm::vec3> positions;
  positions.reserve(mesh.indices.size());
  for (uint32_t i : mesh.indices) positions.push_back(mesh.positions[i]);
  if (!mesh.uvs.empty()) {
    std::vector<glm::vec2> uvs;
    uvs.reserve(mesh.indices.size());
    for (uint32_t i : mesh.indices) uvs.push_back(mesh.uvs[i]);
    mesh.uvs = std::move(uvs);
  }
  mesh.normals.assign(positions.size(), glm::vec3(0.0f, 1.0f, 0.0f));
  for (size_t t = 0; t + 2 < positions.size(); t += 3) {
    glm::vec3 n = glm::cross(positions[t + 1] - positions[t], positions[t + 2] - positions[t]);
    float len = glm::length(n);
    if (len > 0.0f) mesh.normals[t] = mesh.normals[t + 1] = mesh.normals[t + 2] = n / len;
  }
  mesh.positions = std::move(positions);
  mesh.indices.resize(mesh.positions.size());
  std::iota(mesh.indices.begin(), mesh.indices.end(), 0u);
}

Bounds bounds_of(const std::vector<glm::vec3>& positions) {
  if (positions.empty()) return Bounds{};
  Bounds b{positions[0], positions[0]};
  for (const glm::vec3& p : positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

// An attribute in the component formats glTF 2.0 allows it, widened by KHR_mesh_quantization
// (integer positions and texture coordinates, normalised or not; normalised byte/short normals).
std::vector<float> read_attribute(const GltfModel& g, int index, int type, const char* semantic,
                                  const std::string& what, uint64_t cap) {
  const tinygltf::Model& m = g.model;
  const std::string name = what + " " + semantic;
  const std::string s = semantic;
  if (!g.quantized) {
    if (s == "TEXCOORD_0") {
      return read_float_elements(m, index, type, {{kFloat, false}, {kUByte, true}, {kUShort, true}},
                                 name, cap);
    }
    return read_float_elements(m, index, type, {{kFloat, false}}, name, cap);
  }
  if (s == "NORMAL") {
    return read_float_elements(m, index, type, {{kFloat, false}, {kByte, true}, {kShort, true}},
                               name, cap);
  }
  return read_float_elements(m, index, type,
                             {{kFloat, false},
                              {kByte, true},
                              {kByte, false},
                              {kUByte, true},
                              {kUByte, false},
                              {kShort, true},
                              {kShort, false},
                              {kUShort, true},
                              {kUShort, false}},
                             name, cap);
}

// An attribute other than POSITION, which must have one element per vertex.
template <class Vec>
std::vector<Vec> vertex_attribute(const GltfModel& g, int index, int type, const char* semantic,
                                  size_t vertices, const std::string& what, uint64_t cap) {
  std::vector<Vec> v = as_vectors<Vec>(read_attribute(g, index, type, semantic, what, cap));
  if (v.size() != vertices) {
    gltf_fail(what + ": " + semantic + " has " + str(v.size()) + " elements, POSITION has " +
              str(vertices));
  }
  return v;
}

// glTF 3.7.2.2: a morph target holds displacements, and a mesh drawn without animation takes the
// pose base + sum_k w_k * target_k under its default weights (the node's, else the mesh's).
// `values` is the base attribute, one element a vertex; targets without `semantic` add nothing.
template <class Vec>
void morph(const GltfModel& g, const tinygltf::Primitive& p, std::span<const double> weights,
           const char* semantic, int type, std::vector<Vec>& values, const std::string& what,
           uint64_t cap) {
  if (values.empty()) return;
  for (size_t k = 0; k < p.targets.size() && k < weights.size(); ++k) {
    auto found = p.targets[k].find(semantic);
    if (found == p.targets[k].end() || weights[k] == 0.0) continue;
    const std::string name = what + " morph target " + str(k);
    const std::vector<Vec> d =
        as_vectors<Vec>(read_attribute(g, found->second, type, semantic, name, cap));
    if (d.size() != values.size()) {
      gltf_fail(name + ": " + semantic + " has " + str(d.size()) + " elements, the primitive has " +
                str(values.size()));
    }
    const float w = static_cast<float>(weights[k]);
    for (size_t i = 0; i < values.size(); ++i) values[i] += w * d[i];
  }
}

// Vertices beyond kMaxCoordinate (finite floats up to 3.4e38 are valid accessor data) would take
// the camera and the shadow maths out of float range.
void check_coordinates(const std::vector<glm::vec3>& positions, const std::string& what) {
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& v = positions[i];
    for (int c = 0; c < 3; ++c) {
      if (!(std::abs(v[c]) <= kMaxCoordinate)) {
        gltf_fail(what + ": POSITION element " + str(i) + " has a coordinate of " +
                  format_number(v[c]) + ", beyond the renderer's bound of +-1e9");
      }
    }
  }
}

// A strip's or a fan's vertex order as a triangle list, with glTF's winding (3.7.2.1):
// strip p_i = {v_i, v_{i + 1 + i % 2}, v_{i + 2 - i % 2}}, fan p_i = {v_{i+1}, v_{i+2}, v_0}.
std::vector<uint32_t> triangle_list(int mode, const std::vector<uint32_t>& v) {
  if (mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) return v;
  std::vector<uint32_t> out;
  if (v.size() < 3) return out;
  out.reserve(3 * (v.size() - 2));
  for (size_t i = 0; i + 2 < v.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    } else {
      out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
  }
  return out;
}

}  // namespace

bool draws_triangles(int mode) {
  return mode == -1 || mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

std::optional<Mesh> convert_primitive(const GltfModel& g, const tinygltf::Primitive& p,
                                      std::span<const double> weights, const std::string& what,
                                      uint64_t cap) {
  if (!draws_triangles(p.mode)) return std::nullopt;
  auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end()) return std::nullopt;
  Mesh mesh;
  mesh.positions = as_vectors<glm::vec3>(
      read_attribute(g, position->second, TINYGLTF_TYPE_VEC3, "POSITION", what, cap));
  if (p.indices >= 0) {
    mesh.indices = read_index_elements(g.model, p.indices, what + " indices", cap);
  } else {
    mesh.indices.resize(mesh.positions.size());
    std::iota(mesh.indices.begin(), mesh.indices.end(), 0u);
  }
  mesh.indices = triangle_list(p.mode, mesh.indices);
  check_triangles(mesh.indices, mesh.positions.size(), what);
  auto uv = p.attributes.find("TEXCOORD_0");
  if (uv != p.attributes.end()) {
    mesh.uvs = vertex_attribute<glm::vec2>(g, uv->second, TINYGLTF_TYPE_VEC2, "TEXCOORD_0",
                                           mesh.positions.size(), what, cap);
  }
  morph(g, p, weights, "POSITION", TINYGLTF_TYPE_VEC3, mesh.positions, what, cap);
  morph(g, p, weights, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, mesh.uvs, what, cap);
  check_coordinates(mesh.positions, what);
  auto normal = p.attributes.find("NORMAL");
  if (normal == p.attributes.end()) {
    make_flat_normals(mesh);
  } else {
    mesh.normals = vertex_attribute<glm::vec3>(g, normal->second, TINYGLTF_TYPE_VEC3, "NORMAL",
                                               mesh.positions.size(), what, cap);
    morph(g, p, weights, "NORMAL", TINYGLTF_TYPE_VEC3, mesh.normals, what, cap);
    normalize_normals(mesh.normals, what + " NORMAL");
  }
  mesh.bounds = bounds_of(mesh.positions);
  return mesh;
}

}  // namespace twinlight::core
