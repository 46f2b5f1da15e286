#include "core/scene_io/scene_file.hpp"
#include "core/base/error.hpp"
#include "core/scene_io/scene_loader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/scene_io/environment_map.hpp"
#include "core/scene_io/gltf_loader.hpp"
#include "core/scene_io/input_file.hpp"
#include "core/scene_io/scene_staging.hpp"
#include "core/scene_io/uri_policy.hpp"

namespace twinlight::core {
namespace {

using Json = nlohmann::json;

// The format in one place (docs/scene-file.md): the keys each object may hold.
constexpr std::string_view kTopKeys[] = {"gltf",        "transform",     "floor",   "camera",
                                         "camera_path", "sun",           "rigs",    "volumes",
                                         "drop_shadow", "shadow_cookie", "settings"};
constexpr std::string_view kTransformKeys[] = {"scale", "rotation_deg", "translate"};
constexpr std::string_view kFloorKeys[] = {"y", "center", "size", "thickness", "color"};
constexpr std::string_view kCameraKeys[] = {"position", "target", "up", "fov_y_deg", "near", "far"};
constexpr std::string_view kCameraKeyKeys[] = {"position", "target", "time"};
constexpr std::string_view kLightKeys[] = {"from", "color", "intensity"};
constexpr std::string_view kRigsKeys[] = {"light", "dark"};
constexpr std::string_view kRigKeys[] = {"axes", "lights", "sh9_radiance", "environment"};
constexpr std::string_view kEnvironmentKeys[] = {"image", "intensity", "rotation_deg"};
constexpr std::string_view kAxisKeys[] = {"+x", "-x", "+y", "-y", "+z", "-z"};  // RigDesc::Axis
constexpr std::string_view kVolumeKeys[] = {"shape",        "center",        "size",
                                            "rotation_deg", "falloff_start", "scale_bias"};
constexpr std::string_view kDropShadowKeys[] = {"node", "width", "height"};
constexpr std::string_view kSettingsKeys[] = {"exposure", "ssao", "shadows"};
constexpr std::string_view kSsaoKeys[] = {"radius", "method"};
constexpr std::string_view kShadowsKeys[] = {"cascades", "resolution", "pancake", "max_distance"};
constexpr std::string_view kBuiltinPrefix = "builtin:";

// A problem at a key path, thrown inside this file only; parse_scene_json makes it an Error.
struct KeyError {
  std::string path;
  std::string problem;
};

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw KeyError{path, problem};
}

std::string child(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string element(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ...".
std::string without_exception_id(const std::string& what) {
  if (what.rfind("[json.exception.", 0) != 0) return what;
  size_t end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

// Builds the DOM as nlohmann's own parser does, but refuses duplicate keys and knows the key path
// of the value being read, so that a syntax error or a number overflow can name it.
class StrictDomBuilder : public Json::json_sax_t {
 public:
  bool null() override { return add(Json(nullptr)); }
  bool boolean(bool v) override { return add(Json(v)); }
  bool number_integer(Json::number_integer_t v) override { return add(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) override { return add(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t&) override { return add(Json(v)); }
  bool string(Json::string_t& v) override { return add(Json(std::move(v))); }
  bool binary(Json::binary_t& v) override { return add(Json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  // A scene file nests a few levels; deeper is refused before it costs time or stack.
  static constexpr size_t kMaxDepth = 64;
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(Json::string_t& k) override {
    frames_.back().key = k;
    if (frames_.back().value->contains(k)) return stop(path(), "duplicate key");
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const Json::exception& ex) override {
    return stop(path(), "invalid JSON at byte " + std::to_string(position) + ": " +
                            without_exception_id(ex.what()));
  }

  Json& root() { return root_; }
  const std::optional<KeyError>& error() const { return error_; }

 private:
  struct Frame {
    Json* value;
    std::string key;  // the last key read, for objects
  };

  // Puts `v` where the next value of the document goes and returns where it now is.
  Json* place(Json v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& top = *frames_.back().value;
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    Json& slot = top[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }

  bool add(Json v) {
    place(std::move(v));
    return true;
  }
  bool open(Json v) {
    if (frames_.size() >= kMaxDepth) {
      return stop(path(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    frames_.push_back({place(std::move(v)), ""});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  bool stop(std::string at, std::string problem) {
    error_ = KeyError{std::move(at), std::move(problem)};
    return false;
  }

  // An array's open element is its last one; its next element is at size().
  std::string path() const {
    std::string p;
    for (size_t i = 0; i < frames_.size(); ++i) {
      const Json& v = *frames_[i].value;
      bool inner_open = i + 1 < frames_.size();
      if (v.is_array()) p = element(p, v.size() - (inner_open ? 1 : 0));
      if (v.is_object() && !frames_[i].key.empty()) p = child(p, frames_[i].key);
    }
    return p;
  }

  Json root_;
  std::vector<Frame> frames_;
  std::optional<KeyError> error_;
};

Json parse_strict(const std::string& text) {
  StrictDomBuilder builder;
  bool ok = Json::sax_parse(text, &builder);
  if (builder.error()) throw *builder.error();
  if (!ok) fail("", "invalid JSON");
  return std::move(builder.root());
}

const Json* find(const Json& obj, std::string_view key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

void expect(const Json& j, const std::string& path, bool ok, const char* wanted) {
  if (!ok) fail(path, std::string("expected ") + wanted + ", got " + j.type_name());
}

void expect_object(const Json& j, const std::string& path) {
  expect(j, path, j.is_object(), "an object");
}

void check_keys(const Json& obj, const std::string& path,
                std::span<const std::string_view> allowed) {
  for (const auto& [key, value] : obj.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(child(path, key), "unknown key (expected one of: " + list + ")");
  }
}

constexpr double kMaxNumber = 1e9;

float read_float(const Json& j, const std::string& path) {
  expect(j, path, j.is_number(), "a number");
  double v = j.get<double>();
  if (!std::isfinite(v)) fail(path, "number is not finite");
  if (std::abs(v) > std::numeric_limits<float>::max()) {
    fail(path, "number " + format_number(v) + " is out of range for a 32-bit float");
  }
  // One bound for every number of the format: no key needs more, and products of two such numbers
  // (a colour times an intensity, a position less another) stay far inside float range, so no
  // NaN or infinity can come of a finite value in the file.
  if (std::abs(v) > kMaxNumber) {
    fail(path, "number " + format_number(v) + " is beyond the scene file's bound of +-" +
                   format_number(kMaxNumber));
  }
  return static_cast<float>(v);
}

float read_positive(const Json& j, const std::string& path) {
  float v = read_float(j, path);
  if (!(v > 0.0f)) fail(path, "must be > 0, got " + format_number(v));
  return v;
}

float read_non_negative(const Json& j, const std::string& path) {
  float v = read_float(j, path);
  if (!(v >= 0.0f)) fail(path, "must be >= 0, got " + format_number(v));
  return v;
}

glm::vec3 read_vec3(const Json& j, const std::string& path) {
  expect(j, path, j.is_array(), "an array of 3 numbers");
  if (j.size() != 3) {
    fail(path, "expected an array of 3 numbers, got " + std::to_string(j.size()) + " elements");
  }
  return {read_float(j[0], element(path, 0)), read_float(j[1], element(path, 1)),
          read_float(j[2], element(path, 2))};
}

glm::vec3 read_color(const Json& j, const std::string& path) {
  read_vec3(j, path);
  return {read_non_negative(j[0], element(path, 0)), read_non_negative(j[1], element(path, 1)),
          read_non_negative(j[2], element(path, 2))};
}

// A unit vector toward the light.
// The length in double: components near float's limit square past it.
glm::vec3 read_direction(const Json& j, const std::string& path) {
  const glm::dvec3 v(read_vec3(j, path));
  const double len = glm::length(v);
  if (!(len > 1e-12)) fail(path, "direction has zero length");
  return glm::vec3(v / len);
}

void check_camera(const Camera& cam, const Json& j, const std::string& path) {
  if (!(cam.far > cam.near)) {
    fail(child(path, find(j, "far") ? "far" : "near"),
         "far (" + format_number(cam.far) + ") must be greater than near (" + format_number(cam.near) + ")");
  }
  if (double(cam.far) / double(cam.near) > kMaxFarNearRatio) {
    fail(child(path, find(j, "far") ? "far" : "near"),
         "far / near is " + format_number(double(cam.far) / double(cam.near)) + ", over " +
             format_number(kMaxFarNearRatio) + ": the projection has no depth precision left (raise near)");
  }
  const glm::dvec3 view = glm::dvec3(cam.target) - glm::dvec3(cam.position);
  if (!(glm::length(view) > 0.0)) fail(child(path, "target"), "equals the camera position");
  if (!(glm::length(glm::cross(view, glm::dvec3(cam.up))) > 1e-6 * glm::length(view))) {
    fail(child(path, "up"), "is zero or parallel to the view direction");
  }
}

// Keys that are given replace the loaded scene's; the result must still be a usable camera.
void read_camera(const Json& j, const std::string& path, Camera& cam) {
  expect_object(j, path);
  check_keys(j, path, kCameraKeys);
  if (const Json* v = find(j, "position")) cam.position = read_vec3(*v, child(path, "position"));
  if (const Json* v = find(j, "target")) cam.target = read_vec3(*v, child(path, "target"));
  if (const Json* v = find(j, "up")) cam.up = read_vec3(*v, child(path, "up"));
  if (const Json* v = find(j, "fov_y_deg")) {
    cam.fov_y_deg = read_float(*v, child(path, "fov_y_deg"));
    if (!(cam.fov_y_deg > 0.0f && cam.fov_y_deg < 180.0f)) {
      fail(child(path, "fov_y_deg"), "must be in (0, 180), got " + format_number(cam.fov_y_deg));
    }
  }
  if (const Json* v = find(j, "near")) cam.near = read_positive(*v, child(path, "near"));
  if (const Json* v = find(j, "far")) cam.far = read_positive(*v, child(path, "far"));
  check_camera(cam, j, path);
}

const Json& require(const Json& obj, const std::string& path, std::string_view key) {
  const Json* v = find(obj, key);
  if (!v) fail(child(path, key), "required key is missing");
  return *v;
}

// Every field of a keyframe is required: a key that kept the previous one's value would hide a
// typo. The pose must be a usable view with the scene camera's `up`.
CameraKey read_camera_key(const Json& j, const std::string& path, const Camera& cam) {
  expect_object(j, path);
  check_keys(j, path, kCameraKeyKeys);
  CameraKey key;
  key.position = read_vec3(require(j, path, "position"), child(path, "position"));
  key.target = read_vec3(require(j, path, "target"), child(path, "target"));
  key.time = read_non_negative(require(j, path, "time"), child(path, "time"));
  const glm::vec3 view = key.target - key.position;
  if (!(glm::length(view) > 0.0f)) fail(child(path, "target"), "equals the keyframe's position");
  if (!(glm::length(glm::cross(view, cam.up)) > 1e-6f * glm::length(view))) {
    fail(child(path, "target"), "the view from position is parallel to camera.up");
  }
  return key;
}

// The flythrough the headless demo and `bench --path` follow; the scene camera stays the still
// view that `render` draws.
CameraPath read_camera_path(const Json& j, const std::string& path, const Camera& cam) {
  expect(j, path, j.is_array(), "an array of keyframes");
  if (j.size() < 2) {
    fail(path, "needs at least 2 keyframes, got " + std::to_string(j.size()));
  }
  CameraPath out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = element(path, i);
    CameraKey key = read_camera_key(j[i], at, cam);
    if (i > 0 && !(key.time > out.keys.back().time)) {
      fail(child(at, "time"), "must be greater than " + child(element(path, i - 1), "time") + " (" +
                                  format_number(out.keys.back().time) + "), got " + format_number(key.time));
    }
    out.keys.push_back(key);
  }
  return out;
}

void read_sun(const Json& j, const std::string& path, DirectionalLight& sun) {
  expect_object(j, path);
  check_keys(j, path, kLightKeys);
  if (const Json* v = find(j, "from")) sun.from = read_direction(*v, child(path, "from"));
  if (const Json* v = find(j, "color")) sun.color = read_color(*v, child(path, "color"));
  if (const Json* v = find(j, "intensity")) {
    sun.intensity = read_non_negative(*v, child(path, "intensity"));
  }
}

// A rig light may have a negative intensity (it removes light), unlike the sun.
DirectionalLight read_rig_light(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, kLightKeys);
  DirectionalLight light;
  if (const Json* v = find(j, "from")) light.from = read_direction(*v, child(path, "from"));
  if (const Json* v = find(j, "color")) light.color = read_color(*v, child(path, "color"));
  if (const Json* v = find(j, "intensity"))
    light.intensity = read_float(*v, child(path, "intensity"));
  return light;
}

void read_axes(const Json& j, const std::string& path, RigDesc& rig) {
  expect_object(j, path);
  check_keys(j, path, kAxisKeys);
  for (size_t axis = 0; axis < std::size(kAxisKeys); ++axis) {
    if (const Json* v = find(j, kAxisKeys[axis])) {
      rig.axes[axis] = read_vec3(*v, child(path, kAxisKeys[axis]));
    }
  }
}

std::array<glm::vec3, 9> read_sh9(const Json& j, const std::string& path) {
  expect(j, path, j.is_array(), "an array of 9 RGB triples");
  if (j.size() != 9) {
    fail(path, "expected an array of 9 RGB triples, got " + std::to_string(j.size()) + " elements");
  }
  std::array<glm::vec3, 9> sh;
  for (size_t i = 0; i < 9; ++i) sh[i] = read_vec3(j[i], element(path, i));
  return sh;
}

const std::string& read_string(const Json& j, const std::string& path);

// An HDR lat-long map, resolved like a glTF URI (relative to the scene file's folder, under the
// URI policy) and projected to radiance SH9 once (core/scene_io/environment_map.hpp).
EnvironmentDesc read_environment(const Json& j, const std::string& path,
                                 const std::string& base_dir, const LoadOptions& options) {
  expect_object(j, path);
  check_keys(j, path, kEnvironmentKeys);
  EnvironmentDesc env;
  if (const Json* v = find(j, "intensity"))
    env.intensity = read_non_negative(*v, child(path, "intensity"));
  if (const Json* v = find(j, "rotation_deg"))
    env.rotation_deg = read_float(*v, child(path, "rotation_deg"));
  const std::string at = child(path, "image");
  const Json* image = find(j, "image");
  if (!image) fail(at, "required key is missing");
  const std::string& uri = read_string(*image, at);
  Result<std::string> file = resolve_external_uri(uri, base_dir, options.allow_outside_files);
  if (!file) {
    // The policy speaks of a glTF's folder; here the folder is the scene file's.
    std::string why = file.error().message;
    const std::string model = "the model's folder";
    if (size_t p = why.find(model); p != std::string::npos)
      why.replace(p, model.size(), "the scene file's folder");
    fail(at, "'" + uri + "': " + why);
  }
  Result<Sh9> sh = load_environment_sh(*file, options.memory_cap_bytes);
  if (!sh) fail(at, sh.error().message);
  env.image = *file;
  env.radiance_sh = *sh;
  return env;
}

// A rig in the file replaces the loaded scene's rig entirely: what it does not name is zero.
RigDesc read_rig(const Json& j, const std::string& path, const std::string& base_dir,
                 const LoadOptions& options) {
  expect_object(j, path);
  check_keys(j, path, kRigKeys);
  RigDesc rig;
  if (const Json* v = find(j, "axes")) read_axes(*v, child(path, "axes"), rig);
  if (const Json* v = find(j, "lights")) {
    std::string lights = child(path, "lights");
    expect(*v, lights, v->is_array(), "an array of lights");
    for (size_t i = 0; i < v->size(); ++i)
      rig.lights.push_back(read_rig_light((*v)[i], element(lights, i)));
  }
  if (const Json* v = find(j, "sh9_radiance"))
    rig.sh9_radiance = read_sh9(*v, child(path, "sh9_radiance"));
  if (const Json* v = find(j, "environment"))
    rig.environment = read_environment(*v, child(path, "environment"), base_dir, options);
  return rig;
}

void read_rigs(const Json& j, const std::string& path, Scene& scene, const std::string& base_dir,
               const LoadOptions& options) {
  expect_object(j, path);
  check_keys(j, path, kRigsKeys);
  if (const Json* v = find(j, "light"))
    scene.light_rig = read_rig(*v, child(path, "light"), base_dir, options);
  if (const Json* v = find(j, "dark"))
    scene.dark_rig = read_rig(*v, child(path, "dark"), base_dir, options);
}

// An integer in [lo, hi]; 3.0 is not an integer here, as a count in a hand-written file.
int64_t read_int(const Json& j, const std::string& path, int64_t lo, int64_t hi) {
  expect(j, path, j.is_number_integer(), "an integer");
  if (j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(hi)) {
    fail(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(j.get<uint64_t>()));
  }
  int64_t v = j.get<int64_t>();
  if (v < lo || v > hi) {
    fail(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(v));
  }
  return v;
}

const std::string& read_string(const Json& j, const std::string& path) {
  expect(j, path, j.is_string(), "a string");
  const std::string& s = j.get_ref<const std::string&>();
  if (s.empty()) fail(path, "must not be empty");
  return s;
}

Volume read_volume(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, kVolumeKeys);
  Volume vol;
  if (const Json* v = find(j, "shape")) {
    const std::string at = child(path, "shape");
    expect(*v, at, v->is_string(), "a string");
    const std::string& shape = v->get_ref<const std::string&>();
    if (shape == "sphere") {
      vol.shape = Volume::Shape::kSphere;
    } else if (shape == "box") {
      vol.shape = Volume::Shape::kBox;
    } else {
      fail(at, "unknown shape '" + shape + "' (expected sphere or box)");
    }
  }
  if (const Json* v = find(j, "center")) vol.center = read_vec3(*v, child(path, "center"));
  if (const Json* v = find(j, "size")) {
    const std::string at = child(path, "size");
    read_vec3(*v, at);
    vol.size = {read_positive((*v)[0], element(at, 0)), read_positive((*v)[1], element(at, 1)),
                read_positive((*v)[2], element(at, 2))};
  }
  if (const Json* v = find(j, "rotation_deg")) {
    vol.rotation_deg = read_vec3(*v, child(path, "rotation_deg"));
  }
  if (const Json* v = find(j, "falloff_start")) {
    const std::string at = child(path, "falloff_start");
    vol.falloff_start = read_float(*v, at);
    if (!(vol.falloff_start >= 0.0f && vol.falloff_start < 1.0f)) {
      fail(at, "must be in [0, 1), got " + format_number(vol.falloff_start));
    }
  }
  if (const Json* v = find(j, "scale_bias")) {
    const std::string at = child(path, "scale_bias");
    vol.scale_bias = read_float(*v, at);
    if (!(vol.scale_bias >= 1.0f)) fail(at, "must be >= 1, got " + format_number(vol.scale_bias));
  }
  return vol;
}

// The file's volumes replace the loaded scene's (an empty array removes them all).
std::vector<Volume> read_volumes(const Json& j, const std::string& path) {
  expect(j, path, j.is_array(), "an array of volumes");
  std::vector<Volume> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(read_volume(j[i], element(path, i)));
  return out;
}

void expect_node(const Scene& scene, const std::string& name, const std::string& path) {
  if (scene.find_object(name) < 0) {
    fail(path, "no node named '" + name + "' in " + scene.source);
  }
}

// The drop shadow under `node` (core/shadows/drop_shadow.hpp); width and height default to 0.8 and 2 m.
DropShadowDesc read_drop_shadow(const Json& j, const std::string& path, const Scene& scene) {
  expect_object(j, path);
  check_keys(j, path, kDropShadowKeys);
  const Json* node = find(j, "node");
  if (!node) fail(child(path, "node"), "required key is missing");
  DropShadowDesc d;
  d.node = read_string(*node, child(path, "node"));
  if (const Json* v = find(j, "width")) d.width = read_positive(*v, child(path, "width"));
  if (const Json* v = find(j, "height")) d.height = read_positive(*v, child(path, "height"));
  expect_node(scene, d.node, child(path, "node"));
  return d;
}

// Every object of each named node (a glTF node of several primitives is several objects).
void read_shadow_cookie(const Json& j, const std::string& path, Scene& scene) {
  expect(j, path, j.is_array(), "an array of node names");
  for (size_t i = 0; i < j.size(); ++i) read_string(j[i], element(path, i));
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string& name = j[i].get_ref<const std::string&>();
    expect_node(scene, name, element(path, i));
    for (Object& o : scene.objects) o.shadow_cookie = o.shadow_cookie || o.name == name;
  }
}

void read_ssao(const Json& j, const std::string& path, RenderSettings& settings) {
  expect_object(j, path);
  check_keys(j, path, kSsaoKeys);
  if (const Json* v = find(j, "radius"))
    settings.ssao_radius = read_positive(*v, child(path, "radius"));
  if (const Json* v = find(j, "method")) {
    const std::string key = child(path, "method");
    expect(*v, key, v->is_string(), "a string");
    const std::string& name = v->get_ref<const std::string&>();
    const auto m = parse_ssao_method(name);
    if (!m) fail(key, "'" + name + "' is not vo, vo_plain, points, horizon or off");
    settings.ssao_method = *m;
  }
}

void read_shadows(const Json& j, const std::string& path, RenderSettings& settings) {
  expect_object(j, path);
  check_keys(j, path, kShadowsKeys);
  if (const Json* v = find(j, "cascades"))
    settings.shadow_cascades = read_int(*v, child(path, "cascades"), 1, 8);
  if (const Json* v = find(j, "resolution"))
    settings.shadow_resolution = read_int(*v, child(path, "resolution"), 16, 8192);
  if (const Json* v = find(j, "max_distance"))
    settings.shadow_max_distance = read_positive(*v, child(path, "max_distance"));
  if (const Json* v = find(j, "pancake")) {
    const std::string at = child(path, "pancake");
    const std::string mode = read_string(*v, at);
    if (mode == "depth_clamp") {
      settings.shadow_pancake = Pancake::kDepthClamp;
    } else if (mode == "vertex") {
      settings.shadow_pancake = Pancake::kVertex;
    } else {
      fail(at, "expected \"depth_clamp\" or \"vertex\", got \"" + mode + "\"");
    }
  }
}

void read_settings(const Json& j, const std::string& path, RenderSettings& settings) {
  expect_object(j, path);
  check_keys(j, path, kSettingsKeys);
  if (const Json* v = find(j, "exposure"))
    settings.exposure = read_positive(*v, child(path, "exposure"));
  if (const Json* v = find(j, "ssao")) read_ssao(*v, child(path, "ssao"), settings);
  if (const Json* v = find(j, "shadows")) read_shadows(*v, child(path, "shadows"), settings);
}

// True where the file sets settings.GROUP.KEY (read_settings has checked the shapes).
bool has_setting(const Json& root, const char* group, const char* key) {
  const Json* settings = find(root, "settings");
  const Json* g = settings ? find(*settings, group) : nullptr;
  return g && find(*g, key);
}

bool is_builtin(const Json& root) {
  return find(root, "gltf")->get_ref<const std::string&>().rfind(kBuiltinPrefix, 0) == 0;
}

// `gltf` is `builtin:NAME` or a glTF path relative to the scene file's folder.
Scene load_base_scene(const Json& root, const std::string& base_dir, const LoadOptions& options) {
  const Json* gltf = find(root, "gltf");
  if (!gltf) fail("gltf", "required key is missing");
  expect(*gltf, "gltf", gltf->is_string(), "a string");
  const std::string& spec = gltf->get_ref<const std::string&>();
  if (spec.empty()) fail("gltf", "must name a glTF file or builtin:NAME");
  Result<Scene> base =
      spec.rfind(kBuiltinPrefix, 0) == 0
          ? make_builtin_scene(spec.substr(kBuiltinPrefix.size()))
          : load_gltf((std::filesystem::path(base_dir) / spec).lexically_normal().string(),
                      options);
  if (!base) fail("gltf", base.error().message);
  if (spec.rfind(kBuiltinPrefix, 0) != 0) apply_default_lighting(*base);
  return std::move(*base);
}

ModelTransform read_transform(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, kTransformKeys);
  ModelTransform t;
  if (const Json* v = find(j, "scale")) t.scale = read_positive(*v, child(path, "scale"));
  if (const Json* v = find(j, "rotation_deg"))
    t.rotation_deg = read_vec3(*v, child(path, "rotation_deg"));
  if (const Json* v = find(j, "translate")) t.translate = read_vec3(*v, child(path, "translate"));
  return t;
}

FloorDesc read_floor(const Json& j, const std::string& path) {
  expect_object(j, path);
  check_keys(j, path, kFloorKeys);
  FloorDesc f;
  if (const Json* v = find(j, "y")) f.y = read_float(*v, child(path, "y"));
  if (const Json* v = find(j, "center")) {
    const std::string at = child(path, "center");
    expect(*v, at, v->is_array() && v->size() == 2, "an array of 2 numbers [x, z]");
    f.center = {read_float((*v)[0], element(at, 0)), read_float((*v)[1], element(at, 1))};
  }
  if (const Json* v = find(j, "size")) f.size = read_positive(*v, child(path, "size"));
  if (const Json* v = find(j, "thickness"))
    f.thickness = read_positive(*v, child(path, "thickness"));
  if (const Json* v = find(j, "color")) f.color = read_color(*v, child(path, "color"));
  return f;
}

Scene read_scene(const Json& root, const std::string& file, const std::string& base_dir,
                 const LoadOptions& options) {
  expect_object(root, "");
  check_keys(root, "", kTopKeys);
  Scene scene = load_base_scene(root, base_dir, options);
  if (const Json* v = find(root, "transform")) {
    transform_scene(scene, read_transform(*v, "transform"));
    // The loader framed the model where it was; frame it where it now is.
    if (!find(root, "camera"))
      scene.camera = frame_bounds(scene_bounds(scene), scene.camera.fov_y_deg);
  }
  const Bounds model_bounds = scene_bounds(scene);  // the model's own size, before any floor
  if (const Json* v = find(root, "floor")) add_floor(scene, read_floor(*v, "floor"));
  if (const Json* v = find(root, "camera")) read_camera(*v, "camera", scene.camera);
  if (const Json* v = find(root, "camera_path"))
    scene.camera_path = read_camera_path(*v, "camera_path", scene.camera);
  if (const Json* v = find(root, "sun")) read_sun(*v, "sun", scene.sun);
  if (const Json* v = find(root, "rigs")) read_rigs(*v, "rigs", scene, base_dir, options);
  if (const Json* v = find(root, "volumes")) scene.volumes = read_volumes(*v, "volumes");
  if (const Json* v = find(root, "drop_shadow"))
    scene.drop_shadow = read_drop_shadow(*v, "drop_shadow", scene);
  if (const Json* v = find(root, "shadow_cookie")) read_shadow_cookie(*v, "shadow_cookie", scene);
  if (const Json* v = find(root, "settings")) read_settings(*v, "settings", scene.settings);
  // A builtin scene sets its own; a glTF's follow its size where the file leaves them unset.
  if (!is_builtin(root)) {
    fit_settings_to_scene_size(scene, model_bounds, !has_setting(root, "ssao", "radius"),
                               !has_setting(root, "shadows", "max_distance"));
  }
  scene.source = file;
  return scene;
}

}  // namespace

Result<Scene> parse_scene_json(const std::string& text, const std::string& path_for_messages,
                               const std::string& base_dir) {
  return parse_scene_json(text, path_for_messages, base_dir, LoadOptions{});
}

Result<Scene> parse_scene_json(const std::string& text, const std::string& path_for_messages,
                               const std::string& base_dir, const LoadOptions& options) {
  try {
    return read_scene(parse_strict(text), path_for_messages, base_dir, options);
  } catch (const KeyError& e) {
    // A key may hold a newline ("a\n"): the key path is made one line too.
    std::string at = e.path.empty() ? "" : e.path + ": ";
    return bad_input(path_for_messages + ": " + one_line(at + e.problem));
  } catch (const Json::exception& e) {
    return bad_input(path_for_messages + ": " + one_line(without_exception_id(e.what())));
  }
}

Result<Scene> load_scene_file(const std::string& path) {
  return load_scene_file(path, LoadOptions{});
}

Result<Scene> load_scene_file(const std::string& path, const LoadOptions& options) {
  Result<std::string> text = read_input_file(path, kMaxSceneFileBytes);
  if (!text) return text.error();
  return parse_scene_json(*text, path, std::filesystem::path(path).parent_path().string(), options);
}

}  // namespace twinlight::core
