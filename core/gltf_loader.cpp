#include "core/gltf_loader.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

// The one translation unit that compiles tinygltf. Images are not used yet: no stb_image, external
// images are not even read, and embedded ones are skipped by skip_image below.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "core/scene_file.hpp"
#include "core/scene_loader.hpp"

namespace core {
namespace {

// A problem with the file, thrown inside this file only; load_gltf turns it into an Error.
struct GltfError {
  std::string problem;
};

[[noreturn]] void fail(std::string problem) {
  throw GltfError{std::move(problem)};
}

std::string str(size_t n) {
  return std::to_string(n);
}

// tinygltf's messages end in newlines and may hold several, and its JSON library's start with
// "[json.exception.parse_error.101] "; an Error is one line of what is wrong.
std::string one_line(std::string s) {
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos) {
    s = s.substr(s.find("] ") + 2);
  }
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// `i` when it names one of the `n` things called `what`, else an error.
size_t checked_index(int i, size_t n, const std::string& what) {
  if (i < 0 || static_cast<size_t>(i) >= n) {
    fail(what + " " + std::to_string(i) + " does not exist (" + str(n) + " defined)");
  }
  return static_cast<size_t>(i);
}

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

bool is_glb(const std::string& bytes) {
  return bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
}

tinygltf::Model parse_model(const std::string& bytes, const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".glb" && !is_glb(bytes))
    fail("not a binary glTF: the file does not start with 'glTF'");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  std::string base_dir = std::filesystem::path(path).parent_path().string();
  std::string err, warn;
  tinygltf::Model model;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned int>(bytes.size());
  bool ok = is_glb(bytes)
                ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, base_dir)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, base_dir);
  if (!ok) fail(err.empty() ? "tinygltf could not read the file" : err);
  return model;
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown";
  }
}

// Where an accessor's elements lie, checked to fit inside its buffer view and buffer.
struct ElementSpan {
  const unsigned char* first = nullptr;  // null: an accessor without a buffer view is all zeros
  size_t count = 0;
  size_t stride = 0;
  int component_type = 0;
};

const tinygltf::Accessor& checked_accessor(const tinygltf::Model& m, int index, int type,
                                           std::initializer_list<int> component_types,
                                           const std::string& what) {
  const auto& a = m.accessors[checked_index(index, m.accessors.size(), what + ": accessor")];
  std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (a.type != type) fail(name + " is " + type_name(a.type) + ", expected " + type_name(type));
  bool known = false;
  for (int ct : component_types) known = known || a.componentType == ct;
  if (!known) fail(name + " has unsupported component type " + std::to_string(a.componentType));
  if (a.sparse.isSparse) fail(name + " is sparse, which is not supported");
  if (a.count == 0) fail(name + " has no elements");
  return a;
}

// The view [byteOffset, byteOffset + byteLength) inside its buffer's loaded bytes.
const unsigned char* checked_view(const tinygltf::Model& m, int index, const std::string& what) {
  const auto& view =
      m.bufferViews[checked_index(index, m.bufferViews.size(), what + ": bufferView")];
  std::string name = "bufferView " + std::to_string(index);
  const auto& buffer = m.buffers[checked_index(view.buffer, m.buffers.size(), name + ": buffer")];
  size_t size = buffer.data.size();
  if (view.byteLength > size || view.byteOffset > size - view.byteLength) {
    fail(name + " (offset " + str(view.byteOffset) + ", length " + str(view.byteLength) +
         ") overruns buffer " + std::to_string(view.buffer) + " of " + str(size) + " bytes");
  }
  return buffer.data.data() + view.byteOffset;
}

ElementSpan accessor_span(const tinygltf::Model& m, int index, int type,
                          std::initializer_list<int> component_types, const std::string& what) {
  const auto& a = checked_accessor(m, index, type, component_types, what);
  size_t element = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(a.componentType) *
                                       tinygltf::GetNumComponentsInType(a.type));
  ElementSpan span{nullptr, a.count, element, a.componentType};
  if (a.bufferView < 0) return span;
  const unsigned char* view_data = checked_view(m, a.bufferView, what);
  const auto& view = m.bufferViews[a.bufferView];
  std::string name = what + " (accessor " + std::to_string(index) + ")";
  if (view.byteStride != 0) span.stride = view.byteStride;
  if (span.stride < element) {
    fail(name + ": byteStride " + str(span.stride) + " is less than its element size " +
         str(element));
  }
  size_t len = view.byteLength;
  if (a.byteOffset > len || element > len - a.byteOffset ||
      (a.count - 1) > (len - a.byteOffset - element) / span.stride) {
    fail(name + ": " + str(a.count) + " elements from offset " + str(a.byteOffset) +
         " overrun bufferView " + std::to_string(a.bufferView) + " of " + str(len) + " bytes");
  }
  span.first = view_data + a.byteOffset;
  return span;
}

std::vector<glm::vec3> read_vec3s(const tinygltf::Model& m, int index, const std::string& what) {
  ElementSpan span =
      accessor_span(m, index, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, what);
  std::vector<glm::vec3> out(span.count, glm::vec3(0.0f));
  if (span.first == nullptr) return out;
  for (size_t i = 0; i < span.count; ++i) {
    std::memcpy(&out[i], span.first + i * span.stride, sizeof(glm::vec3));
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
      fail(what + " element " + str(i) + " is not finite");
    }
  }
  return out;
}

uint32_t read_index(const unsigned char* p, int component_type) {
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    uint16_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& m, int index, const std::string& what) {
  ElementSpan span =
      accessor_span(m, index, TINYGLTF_TYPE_SCALAR,
                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                    what);
  std::vector<uint32_t> out(span.count, 0);
  if (span.first == nullptr) return out;
  for (size_t i = 0; i < span.count; ++i) {
    out[i] = read_index(span.first + i * span.stride, span.component_type);
  }
  return out;
}

void check_triangles(const std::vector<uint32_t>& indices, size_t vertex_count,
                     const std::string& what) {
  if (indices.size() % 3 != 0) {
    fail(what + ": " + str(indices.size()) + " indices do not make whole triangles");
  }
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertex_count) {
      fail(what + ": index " + str(i) + " is " + std::to_string(indices[i]) +
           ", out of range for " + str(vertex_count) + " vertices");
    }
  }
}

void normalize_normals(std::vector<glm::vec3>& normals, const std::string& what) {
  for (size_t i = 0; i < normals.size(); ++i) {
    float len = glm::length(normals[i]);
    if (!(len > 1e-20f)) fail(what + " element " + str(i) + " has zero length");
    normals[i] /= len;
  }
}

// Un-indexes the triangles and gives each its face normal, for primitives without NORMAL.
void make_flat_normals(Mesh& mesh) {
  std::vector<glm::vec3> positions;
  positions.reserve(mesh.indices.size());
  for (uint32_t i : mesh.indices) positions.push_back(mesh.positions[i]);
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

// A triangle primitive as a Mesh; nullopt for other modes and for primitives without POSITION,
// which glTF says to skip.
std::optional<Mesh> convert_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p,
                                      const std::string& what) {
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) return std::nullopt;
  auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end()) return std::nullopt;
  Mesh mesh;
  mesh.positions = read_vec3s(m, position->second, what + " POSITION");
  if (p.indices >= 0) {
    mesh.indices = read_indices(m, p.indices, what + " indices");
  } else {
    mesh.indices.resize(mesh.positions.size());
    std::iota(mesh.indices.begin(), mesh.indices.end(), 0u);
  }
  check_triangles(mesh.indices, mesh.positions.size(), what);
  auto normal = p.attributes.find("NORMAL");
  if (normal == p.attributes.end()) {
    make_flat_normals(mesh);
  } else {
    mesh.normals = read_vec3s(m, normal->second, what + " NORMAL");
    if (mesh.normals.size() != mesh.positions.size()) {
      fail(what + ": NORMAL has " + str(mesh.normals.size()) + " elements, POSITION has " +
           str(mesh.positions.size()));
    }
    normalize_normals(mesh.normals, what + " NORMAL");
  }
  mesh.bounds = bounds_of(mesh.positions);
  return mesh;
}

void check_finite(const std::vector<double>& v, size_t expected_size, const std::string& what) {
  if (v.size() != expected_size) {
    fail(what + " has " + str(v.size()) + " numbers, expected " + str(expected_size));
  }
  for (double x : v) {
    if (!std::isfinite(x)) fail(what + " is not finite");
  }
}

glm::mat4 local_matrix(const tinygltf::Node& n, const std::string& what) {
  if (!n.matrix.empty()) {
    check_finite(n.matrix, 16, what + " matrix");
    return glm::mat4(glm::make_mat4(n.matrix.data()));  // both column-major
  }
  glm::mat4 t(1.0f), r(1.0f), s(1.0f);
  if (!n.translation.empty()) {
    check_finite(n.translation, 3, what + " translation");
    t[3] = glm::vec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  }
  if (!n.rotation.empty()) {
    check_finite(n.rotation, 4, what + " rotation");
    glm::quat q(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2]));
    if (!(glm::length(q) > 1e-6f)) fail(what + " rotation is a zero quaternion");
    r = glm::mat4_cast(glm::normalize(q));
  }
  if (!n.scale.empty()) {
    check_finite(n.scale, 3, what + " scale");
    s = glm::scale(glm::mat4(1.0f), glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
  }
  return t * r * s;
}

// parent[i]: the node whose children list node i, or -1. Fails on a child index out of range, a
// node with two parents, or a cycle (a node that is its own ancestor).
std::vector<int> parents_of(const tinygltf::Model& m) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t p = 0; p < m.nodes.size(); ++p) {
    for (int c : m.nodes[p].children) {
      size_t ci = checked_index(c, m.nodes.size(), "node " + str(p) + ": child node");
      if (parent[ci] != -1) {
        fail("node " + str(ci) + " is a child of both node " + std::to_string(parent[ci]) +
             " and node " + str(p));
      }
      parent[ci] = static_cast<int>(p);
    }
  }
  std::vector<char> state(m.nodes.size(), 0);  // 0 unseen, 1 on this walk, 2 reaches a root
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    std::vector<int> walk;
    int j = static_cast<int>(i);
    for (; j != -1 && state[j] == 0; j = parent[j]) {
      state[j] = 1;
      walk.push_back(j);
    }
    if (j != -1 && state[j] == 1) {
      fail("the node hierarchy has a cycle: node " + std::to_string(j) + " is its own ancestor");
    }
    for (int w : walk) state[w] = 2;
  }
  return parent;
}

// The default scene's root nodes, else scene 0's, else every node without a parent.
std::vector<int> root_nodes(const tinygltf::Model& m, const std::vector<int>& parent) {
  std::vector<int> roots;
  if (m.defaultScene >= 0 || !m.scenes.empty()) {
    int s = m.defaultScene >= 0 ? m.defaultScene : 0;
    roots = m.scenes[checked_index(s, m.scenes.size(), "default scene")].nodes;
  } else {
    for (size_t i = 0; i < parent.size(); ++i) {
      if (parent[i] == -1) roots.push_back(static_cast<int>(i));
    }
  }
  std::vector<char> listed(m.nodes.size(), 0);
  for (int r : roots) {
    size_t ri = checked_index(r, m.nodes.size(), "scene root node");
    if (parent[ri] != -1) {
      fail("the scene lists node " + str(ri) + " as a root, but it is a child of node " +
           std::to_string(parent[ri]));
    }
    if (listed[ri]) fail("the scene lists node " + str(ri) + " twice");
    listed[ri] = 1;
  }
  return roots;
}

// Fills a Scene from a checked model: meshes and materials are converted once, when a node
// first uses them.
class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& m, Scene& scene) : m_(m), scene_(scene) {}

  // Walks the tree under `root` (a forest, after parents_of and root_nodes) without recursion.
  void add_tree(int root) {
    std::vector<std::pair<int, glm::mat4>> stack{{root, glm::mat4(1.0f)}};
    while (!stack.empty()) {
      auto [index, parent_world] = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = m_.nodes[index];
      glm::mat4 world = parent_world * local_matrix(node, "node " + std::to_string(index));
      if (node.mesh >= 0) add_objects(index, world);
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
        stack.emplace_back(*c, world);
      }
    }
  }

 private:
  void add_objects(int node_index, const glm::mat4& world) {
    const tinygltf::Node& node = m_.nodes[node_index];
    std::string what = "node " + std::to_string(node_index) + ": mesh";
    size_t mesh = checked_index(node.mesh, m_.meshes.size(), what);
    const std::vector<int>& prims = meshes_of(mesh);
    for (size_t k = 0; k < prims.size(); ++k) {
      if (prims[k] < 0) continue;
      Object o;
      o.name = !node.name.empty()              ? node.name
               : !m_.meshes[mesh].name.empty() ? m_.meshes[mesh].name
                                               : "node " + std::to_string(node_index);
      o.mesh = prims[k];
      o.material = material_of(m_.meshes[mesh].primitives[k].material, mesh, k);
      o.world = world;
      scene_.objects.push_back(std::move(o));
    }
  }

  // The Mesh index of each primitive of glTF mesh `mesh`, -1 for skipped primitives.
  const std::vector<int>& meshes_of(size_t mesh) {
    auto found = mesh_cache_.find(mesh);
    if (found != mesh_cache_.end()) return found->second;
    const tinygltf::Mesh& gm = m_.meshes[mesh];
    std::vector<int> out;
    for (size_t k = 0; k < gm.primitives.size(); ++k) {
      std::string what = "mesh " + str(mesh) + " primitive " + str(k);
      std::optional<Mesh> converted = convert_primitive(m_, gm.primitives[k], what);
      if (!converted) {
        out.push_back(-1);
        continue;
      }
      converted->name = gm.name.empty() ? "mesh " + str(mesh) : gm.name;
      if (gm.primitives.size() > 1) converted->name += "#" + str(k);
      out.push_back(static_cast<int>(scene_.meshes.size()));
      scene_.meshes.push_back(std::move(*converted));
    }
    return mesh_cache_[mesh] = std::move(out);
  }

  int material_of(int material, size_t mesh, size_t k) {
    if (material < 0) return default_material();
    std::string what = "mesh " + str(mesh) + " primitive " + str(k) + ": material";
    size_t index = checked_index(material, m_.materials.size(), what);
    auto found = material_cache_.find(index);
    if (found != material_cache_.end()) return found->second;
    const tinygltf::Material& gm = m_.materials[index];
    const std::vector<double>& f = gm.pbrMetallicRoughness.baseColorFactor;
    check_finite(f, 4, "material " + str(index) + " baseColorFactor");
    scene_.materials.push_back(Material{gm.name, glm::vec3(f[0], f[1], f[2])});
    return material_cache_[index] = static_cast<int>(scene_.materials.size() - 1);
  }

  int default_material() {
    if (default_material_ < 0) {
      default_material_ = static_cast<int>(scene_.materials.size());
      scene_.materials.push_back(Material{"default", glm::vec3(0.8f)});
    }
    return default_material_;
  }

  const tinygltf::Model& m_;
  Scene& scene_;
  std::map<size_t, std::vector<int>> mesh_cache_;
  std::map<size_t, int> material_cache_;
  int default_material_ = -1;
};

Scene build_scene(const tinygltf::Model& m, const std::string& path) {
  Scene scene;
  scene.source = path;
  std::vector<int> parent = parents_of(m);
  SceneBuilder builder(m, scene);
  for (int root : root_nodes(m, parent)) builder.add_tree(root);
  scene.camera = frame_bounds(scene_bounds(scene));
  return scene;
}

}  // namespace

Result<Scene> load_gltf(const std::string& path) {
  Result<std::string> bytes = read_input_file(path, kMaxGltfFileBytes);
  if (!bytes) return bytes.error();
  try {
    return build_scene(parse_model(*bytes, path), path);
  } catch (const GltfError& e) {
    return bad_input(path + ": " + one_line(e.problem));
  } catch (const std::exception& e) {  // tinygltf's JSON library, or memory
    return bad_input(path + ": " + one_line(e.what()));
  }
}

}  // namespace core
