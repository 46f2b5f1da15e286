#include "core/scene_io/gltf_loader.hpp"
#include "core/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/scene_io/gltf_accessors.hpp"
#include "core/scene_io/gltf_parse.hpp"
#include "core/scene_io/gltf_primitive.hpp"
#include "core/scene_io/gltf_texture_transform.hpp"
#include "core/scene_io/input_file.hpp"
#include "core/scene_io/texture_decode.hpp"

namespace twinlight::core {
namespace {

// A light's colour and intensity, at most: the scene file's bound on every number.
constexpr double kMaxLightValue = 1e9;

std::string str(size_t n) {
  return std::to_string(n);
}

// `i` when it names one of the `n` things called `what`, else an error.
size_t checked_index(int i, size_t n, const std::string& what) {
  if (i < 0 || static_cast<size_t>(i) >= n) {
    gltf_fail(what + " " + std::to_string(i) + " does not exist (" + str(n) + " defined)");
  }
  return static_cast<size_t>(i);
}

void check_finite(const std::vector<double>& v, size_t expected_size, const std::string& what) {
  if (v.size() != expected_size) {
    gltf_fail(what + " has " + str(v.size()) + " numbers, expected " + str(expected_size));
  }
  for (double x : v) {
    if (!std::isfinite(x) || std::abs(x) > 3.4e38) gltf_fail(what + " is not a finite float");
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
    if (!(glm::length(q) > 1e-6f)) gltf_fail(what + " rotation is a zero quaternion");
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
        gltf_fail("node " + str(ci) + " is a child of both node " + std::to_string(parent[ci]) +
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
      gltf_fail("the node hierarchy has a cycle: node " + std::to_string(j) +
                " is its own ancestor");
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
      gltf_fail("the scene lists node " + str(ri) + " as a root, but it is a child of node " +
                std::to_string(parent[ri]));
    }
    if (listed[ri]) gltf_fail("the scene lists node " + str(ri) + " twice");
    listed[ri] = 1;
  }
  return roots;
}

std::string node_label(const tinygltf::Model& m, int index) {
  const std::string& name = m.nodes[index].name;
  return "node " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

// The index a node's KHR_lights_punctual extension names, or -1.
int light_of(const tinygltf::Node& node) {
  auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end() || !ext->second.IsObject()) return -1;
  const tinygltf::Value& light = ext->second.Get("light");
  if (!light.IsInt()) return -2;  // present but not an index
  return light.Get<int>();
}

// A camera placed by a node, before its far plane is known for an infinite projection.
struct PlacedCamera {
  std::string name;
  Camera camera;
  bool infinite = false;
};

// Fills a Scene from a checked model: meshes, materials and textures are converted once, when a
// node first uses them.
class SceneBuilder {
 public:
  SceneBuilder(GltfModel& g, Scene& scene, const LoadOptions& options)
      : g_(g), m_(g.model), scene_(scene), options_(options) {}

  // Walks the tree under `root` (a forest, after parents_of and root_nodes) without recursion.
  void add_tree(int root) {
    std::vector<std::pair<int, glm::mat4>> stack{{root, glm::mat4(1.0f)}};
    while (!stack.empty()) {
      auto [index, parent_world] = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = m_.nodes[index];
      glm::mat4 world = parent_world * local_matrix(node, "node " + std::to_string(index));
      if (node.mesh >= 0) add_objects(index, world);
      if (node.camera >= 0) add_camera(index, world);
      if (node.extensions.count("KHR_lights_punctual")) add_light(index, world);
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
        stack.emplace_back(*c, world);
      }
    }
  }

  // Meshes no node places are checked as well (indices in range, counts that agree), then dropped:
  // a file is refused as a whole whether or not its broken part is drawn.
  void check_unused_meshes() {
    for (size_t mesh = 0; mesh < m_.meshes.size(); ++mesh) {
      if (placed_meshes_.count(mesh)) continue;
      const tinygltf::Mesh& gm = m_.meshes[mesh];
      const std::vector<double> weights = weights_of(gm.weights, gm, "mesh " + str(mesh));
      for (size_t k = 0; k < gm.primitives.size(); ++k) {
        convert_primitive(g_, gm.primitives[k], weights,
                          "mesh " + str(mesh) + " primitive " + str(k), options_.memory_cap_bytes);
      }
    }
  }

  // After every object is placed: far planes of infinite cameras, and the notes.
  void finish() {
    const Bounds b = scene_bounds(scene_);
    for (PlacedCamera& c : cameras_) {
      if (c.infinite) {
        float reach = 0.0f;
        for (int corner = 0; corner < 8; ++corner) {
          glm::vec3 p((corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y,
                      (corner & 4) ? b.max.z : b.min.z);
          reach = std::max(reach, glm::length(p - c.camera.position));
        }
        c.camera.far = std::max(2.0f * reach, 1000.0f * c.camera.near);
      }
      scene_.cameras.emplace_back(c.name, c.camera);
    }
    if (!m_.skins.empty()) {
      scene_.notes.push_back(str(m_.skins.size()) +
                             " skin(s) ignored: skinned meshes are drawn in their rest pose, "
                             "placed by their nodes");
    }
    if (!m_.animations.empty()) {
      scene_.notes.push_back(str(m_.animations.size()) +
                             " animation(s) ignored: the scene is drawn at rest");
    }
    if (extra_suns_ > 0) {
      scene_.notes.push_back(str(extra_suns_) +
                             " more directional light(s) ignored: the first one is the sun");
    }
    if (other_lights_ > 0) {
      scene_.notes.push_back(str(other_lights_) + " point or spot light(s) ignored");
    }
  }

 private:
  void add_objects(int node_index, const glm::mat4& world) {
    const tinygltf::Node& node = m_.nodes[node_index];
    std::string what = "node " + std::to_string(node_index) + ": mesh";
    size_t mesh = checked_index(node.mesh, m_.meshes.size(), what);
    const tinygltf::Mesh& gm = m_.meshes[mesh];
    // The node's default morph weights override the mesh's (glTF 3.7.2.2).
    const std::vector<double> weights =
        node.weights.empty() ? weights_of(gm.weights, gm, "mesh " + str(mesh))
                             : weights_of(node.weights, gm, node_label(m_, node_index));
    const std::vector<int>& prims = meshes_of(mesh, weights);
    // glTF 3.7.4: a node whose world matrix has a negative determinant mirrors its mesh, and the
    // winding flips with it, or the mesh is drawn inside out.
    const bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
    for (size_t k = 0; k < prims.size(); ++k) {
      if (prims[k] < 0) continue;
      Object o;
      o.name = !node.name.empty()              ? node.name
               : !m_.meshes[mesh].name.empty() ? m_.meshes[mesh].name
                                               : "node " + std::to_string(node_index);
      o.material = material_of(m_.meshes[mesh].primitives[k].material, mesh, k);
      o.mesh = mirrored ? mirrored_mesh(prims[k]) : prims[k];
      o.world = world;
      check_placement(scene_.meshes[o.mesh].bounds, world, node_index);
      scene_.objects.push_back(std::move(o));
    }
  }

  // A perspective camera looks down its node's -Z with +Y up (glTF's convention).
  void add_camera(int node_index, const glm::mat4& world) {
    const std::string what = node_label(m_, node_index) + ": camera";
    const size_t ci = checked_index(m_.nodes[node_index].camera, m_.cameras.size(), what);
    const tinygltf::Camera& gc = m_.cameras[ci];
    PlacedCamera c;
    c.name = !gc.name.empty()                     ? gc.name
             : !m_.nodes[node_index].name.empty() ? m_.nodes[node_index].name
                                                  : "camera " + str(ci);
    if (gc.type != "perspective") {
      scene_.notes.push_back("camera '" + c.name + "' (" + gc.type +
                             ") skipped: only "
                             "perspective cameras are supported");
      return;
    }
    const tinygltf::PerspectiveCamera& p = gc.perspective;
    const glm::vec3 forward = glm::vec3(world * glm::vec4(0, 0, -1, 0));
    const glm::vec3 up = glm::vec3(world * glm::vec4(0, 1, 0, 0));
    const float fl = glm::length(forward), ul = glm::length(up);
    std::string problem;
    if (!(p.yfov > 0.0 && p.yfov < 3.1415)) problem = "yfov is not in (0, pi)";
    if (!(p.znear > 0.0 && p.znear < 1e30)) problem = "znear is not positive";
    if (p.zfar != 0.0 && !(p.zfar > p.znear && p.zfar < 1e30)) problem = "zfar is not beyond znear";
    if (problem.empty() && p.zfar != 0.0 && p.zfar / p.znear > kMaxFarNearRatio)
      problem = "zfar / znear is over 1e7: the projection has no depth precision left";
    if (!(fl > 1e-12f && ul > 1e-12f) || !std::isfinite(fl) || !std::isfinite(ul) ||
        glm::length(glm::cross(forward / fl, up / ul)) < 1e-6f) {
      problem = "its node's transform is degenerate";
    }
    const glm::vec3 at(world[3]);
    if (!(glm::max(glm::abs(at.x), glm::max(glm::abs(at.y), glm::abs(at.z))) <= kMaxCoordinate))
      problem = "its node places it beyond the renderer's bound of +-1e9";
    if (!problem.empty()) {
      scene_.notes.push_back("camera '" + c.name + "' skipped: " + problem);
      return;
    }
    c.camera.position = glm::vec3(world[3]);
    c.camera.target = c.camera.position + forward / fl;
    c.camera.up = up / ul;
    c.camera.fov_y_deg = static_cast<float>(glm::degrees(p.yfov));
    c.camera.near = static_cast<float>(p.znear);
    c.camera.far = static_cast<float>(p.zfar);
    c.infinite = p.zfar == 0.0;
    cameras_.push_back(std::move(c));
  }

  // A KHR_lights_punctual directional light becomes the sun: it shines down its node's -Z, so it
  // comes *from* the node's +Z. glTF gives a directional light's intensity in lux; it is used as
  // it is, as the sun's intensity multiplier (a unit-intensity white sun lights a facing albedo-1
  // surface to 1), with no photometric conversion.
  void add_light(int node_index, const glm::mat4& world) {
    const std::string what = node_label(m_, node_index) + ": KHR_lights_punctual light";
    const int li = light_of(m_.nodes[node_index]);
    const tinygltf::Light& light = m_.lights[checked_index(li, m_.lights.size(), what)];
    if (light.type != "directional") {
      ++other_lights_;
      return;
    }
    if (has_sun_) {
      ++extra_suns_;
      return;
    }
    glm::vec3 color(1.0f);
    if (!light.color.empty()) {
      check_finite(light.color, 3, what + " color");
      color = glm::vec3(light.color[0], light.color[1], light.color[2]);
    }
    if (color.r < 0 || color.g < 0 || color.b < 0) gltf_fail(what + " color is negative");
    // Bounded as a scene file's sun is, so that intensity x colour x albedo x exposure stays a
    // float: a sun of 3e38 made `direct` infinite.
    if (glm::max(color.r, glm::max(color.g, color.b)) > kMaxLightValue)
      gltf_fail(what + " color is beyond +-1e9");
    if (!std::isfinite(light.intensity) || light.intensity < 0 || light.intensity > kMaxLightValue) {
      gltf_fail(what + " intensity is not a number in [0, 1e9]");
    }
    const glm::vec3 from = glm::vec3(world * glm::vec4(0, 0, 1, 0));
    const float len = glm::length(from);
    if (!(len > 1e-12f) || !std::isfinite(len)) {
      scene_.notes.push_back(what + " skipped: its node's transform is degenerate");
      return;
    }
    scene_.sun = {from / len, color, static_cast<float>(light.intensity)};
    scene_.sun_from_file = true;
    has_sun_ = true;
  }

  // A mesh placed beyond kMaxCoordinate (a translate of 1e30, a scale of 1e35) would take the
  // camera and the shadow maths out of float range: refused, naming the node.
  void check_placement(const Bounds& local, const glm::mat4& world, int node_index) {
    const Bounds b = transform_bounds(local, world);
    for (int c = 0; c < 3; ++c) {
      const float reach = std::max(std::abs(b.min[c]), std::abs(b.max[c]));
      if (!(reach <= kMaxCoordinate)) {
        gltf_fail(node_label(m_, node_index) + " places its mesh at a coordinate of " +
                  format_number(reach) + ", beyond the renderer's bound of +-1e9");
      }
    }
  }

  // A glTF mesh's or node's default morph weights, checked against the mesh's targets.
  std::vector<double> weights_of(const std::vector<double>& weights, const tinygltf::Mesh& gm,
                                 const std::string& what) {
    if (weights.empty()) return {};
    for (const tinygltf::Primitive& p : gm.primitives) {
      if (p.targets.size() != weights.size()) {
        gltf_fail(what + ": " + str(weights.size()) + " morph weights for a primitive of " +
                  str(p.targets.size()) + " morph targets");
      }
    }
    check_finite(weights, weights.size(), what + " weights");
    for (double w : weights) {
      if (std::abs(w) > 1e9) gltf_fail(what + " weights: a weight is beyond +-1e9");
    }
    return weights;
  }

  // The Mesh `mesh` with every triangle's winding reversed, made once, for mirrored nodes.
  int mirrored_mesh(int mesh) {
    auto found = mirrored_cache_.find(mesh);
    if (found != mirrored_cache_.end()) return found->second;
    Mesh copy = scene_.meshes[mesh];
    for (size_t t = 0; t + 2 < copy.indices.size(); t += 3) std::swap(copy.indices[t + 1], copy.indices[t + 2]);
    copy.name += " (mirrored)";
    scene_.meshes.push_back(std::move(copy));
    return mirrored_cache_[mesh] = static_cast<int>(scene_.meshes.size()) - 1;
  }

  // The Mesh index of each primitive of glTF mesh `mesh` posed by morph `weights`, -1 for skipped
  // primitives.
  const std::vector<int>& meshes_of(size_t mesh, const std::vector<double>& weights) {
    placed_meshes_.insert(mesh);
    const auto key = std::make_pair(mesh, weights);
    auto found = mesh_cache_.find(key);
    if (found != mesh_cache_.end()) return found->second;
    const tinygltf::Mesh& gm = m_.meshes[mesh];
    std::vector<int> out;
    for (size_t k = 0; k < gm.primitives.size(); ++k) {
      std::string what = "mesh " + str(mesh) + " primitive " + str(k);
      std::optional<Mesh> converted =
          convert_primitive(g_, gm.primitives[k], weights, what, options_.memory_cap_bytes);
      if (!converted) {
        if (!draws_triangles(gm.primitives[k].mode)) {
          scene_.notes.push_back(what + " skipped: mode " + str(gm.primitives[k].mode) +
                                 " (points or lines) is not drawn");
        }
        out.push_back(-1);
        continue;
      }
      // A primitive has one material: its texture transform is applied to its coordinates here.
      const auto t = uv_transforms_.find(material_of(gm.primitives[k].material, mesh, k));
      if (t != uv_transforms_.end()) {
        for (glm::vec2& uv : converted->uvs) uv = glm::vec2(t->second * glm::vec3(uv, 1.0f));
      }
      converted->name = gm.name.empty() ? "mesh " + str(mesh) : gm.name;
      if (gm.primitives.size() > 1) converted->name += "#" + str(k);
      out.push_back(static_cast<int>(scene_.meshes.size()));
      scene_.meshes.push_back(std::move(*converted));
    }
    return mesh_cache_[key] = std::move(out);
  }

  int material_of(int material, size_t mesh, size_t k) {
    if (material < 0) return default_material();
    std::string what = "mesh " + str(mesh) + " primitive " + str(k) + ": material";
    size_t index = checked_index(material, m_.materials.size(), what);
    auto found = material_cache_.find(index);
    if (found != material_cache_.end()) return found->second;
    const tinygltf::Material& gm = m_.materials[index];
    const std::string label = "material " + str(index);
    const std::vector<double>& f = gm.pbrMetallicRoughness.baseColorFactor;
    check_finite(f, 4, label + " baseColorFactor");
    // glTF 5.22: each in [0, 1]. A factor of 3e38 would make the colour infinite.
    for (double c : f) {
      if (c < 0.0 || c > 1.0)
        gltf_fail(label + " baseColorFactor " + format_number(c) + " is outside [0, 1]");
    }
    Material mat;
    mat.name = gm.name;
    mat.base_color = glm::vec3(f[0], f[1], f[2]);
    const tinygltf::TextureInfo& tex = gm.pbrMetallicRoughness.baseColorTexture;
    if (tex.index >= 0) {
      mat.base_color_texture = texture_of(tex.index, label + " baseColorTexture");
      const std::optional<UvTransform> t =
          texture_transform(tex.extensions, label + " baseColorTexture");
      const int tex_coord = t && t->tex_coord >= 0 ? t->tex_coord : tex.texCoord;
      if (tex_coord != 0) {
        scene_.notes.push_back(label + " samples its base colour with TEXCOORD_" +
                               std::to_string(tex_coord) + "; only TEXCOORD_0 is read");
      }
      if (t) uv_transforms_[static_cast<int>(scene_.materials.size())] = t->matrix;
    }
    scene_.materials.push_back(std::move(mat));
    return material_cache_[index] = static_cast<int>(scene_.materials.size() - 1);
  }

  // glTF texture -> image -> one decoded Texture per image, shared by the materials using it.
  int texture_of(int texture, const std::string& what) {
    const size_t ti = checked_index(texture, m_.textures.size(), what + ": texture");
    const int source = m_.textures[ti].source;
    const size_t ii =
        checked_index(source, g_.images.size(), what + ": texture " + str(ti) + " source: image");
    auto found = texture_cache_.find(ii);
    if (found != texture_cache_.end()) return found->second;
    GltfImage& image = g_.images[ii];
    std::vector<uint8_t> file_bytes;
    std::span<const uint8_t> encoded(image.bytes);
    if (!image.file.empty()) {
      Result<std::string> read = read_input_file(image.file, options_.memory_cap_bytes);
      if (!read) gltf_fail(image.label + ": " + read.error().message);
      file_bytes.assign(read->begin(), read->end());
      encoded = file_bytes;
    } else if (image.buffer_view >= 0) {
      const size_t vi =
          checked_index(image.buffer_view, m_.bufferViews.size(), image.label + ": bufferView");
      const tinygltf::BufferView& v = m_.bufferViews[vi];
      // check_views_and_accessors has checked every view against its buffer.
      encoded =
          std::span<const uint8_t>(m_.buffers[v.buffer].data.data() + v.byteOffset, v.byteLength);
    }
    Result<Texture> decoded =
        decode_texture(encoded, image.label, kMaxTextureSide, &texture_budget_);
    if (!decoded) gltf_fail(decoded.error().message);
    scene_.textures.push_back(std::move(*decoded));
    image.bytes = {};
    return texture_cache_[ii] = static_cast<int>(scene_.textures.size() - 1);
  }

  int default_material() {
    if (default_material_ < 0) {
      default_material_ = static_cast<int>(scene_.materials.size());
      Material mat;
      mat.name = "default";
      scene_.materials.push_back(mat);
    }
    return default_material_;
  }

  GltfModel& g_;
  const tinygltf::Model& m_;
  Scene& scene_;
  LoadOptions options_;
  std::map<std::pair<size_t, std::vector<double>>, std::vector<int>> mesh_cache_;
  std::set<size_t> placed_meshes_;
  std::map<int, int> mirrored_cache_;
  std::map<int, glm::mat3> uv_transforms_;  // KHR_texture_transform, by Material index
  std::map<size_t, int> material_cache_;
  std::map<size_t, int> texture_cache_;
  int default_material_ = -1;
  uint64_t texture_budget_ = kMaxTextureBytes;
  std::vector<PlacedCamera> cameras_;
  bool has_sun_ = false;
  size_t extra_suns_ = 0;
  size_t other_lights_ = 0;
};

Scene build_scene(GltfModel& g, const std::string& path, const LoadOptions& options) {
  Scene scene;
  scene.source = path;
  std::vector<int> parent = parents_of(g.model);
  SceneBuilder builder(g, scene, options);
  for (int root : root_nodes(g.model, parent)) builder.add_tree(root);
  builder.check_unused_meshes();
  builder.finish();
  scene.camera = frame_bounds(scene_bounds(scene));
  return scene;
}

}  // namespace

Result<Scene> load_gltf(const std::string& path) {
  return load_gltf(path, LoadOptions{});
}

Result<Scene> load_gltf(const std::string& path, const LoadOptions& options) {
  Result<std::string> bytes =
      read_input_file(path, std::min<uint64_t>(kMaxGltfFileBytes, options.memory_cap_bytes));
  if (!bytes) return bytes.error();
  return load_gltf_from_memory(*bytes, path, std::filesystem::path(path).parent_path().string(),
                               options);
}

Result<Scene> load_gltf_from_memory(std::string_view bytes, const std::string& path,
                                    const std::string& model_dir, const LoadOptions& options) {
  try {
    GltfModel model = parse_gltf_model(bytes, path, model_dir, options);
    return build_scene(model, path, options);
  } catch (const GltfError& e) {
    return bad_input(path + ": " + one_line(e.problem));
  } catch (const std::exception& e) {  // the JSON library, or memory
    return bad_input(path + ": " + one_line(e.what()));
  }
}

}  // namespace twinlight::core
