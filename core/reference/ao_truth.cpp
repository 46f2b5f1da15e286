#include "core/reference/ao_truth.hpp"

#include "core/base/low_discrepancy.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>
#include <unordered_map>
#include <vector>

namespace twinlight::core {

struct SceneRaycaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  bool closed = true;
};

namespace {

// A ray from org along dir over (tnear, tfar), no hit yet.
RTCRayHit ray_hit(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) {
  RTCRayHit rh{};
  rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// A mesh bounds a volume when its triangles' edges cancel: every directed edge a -> b (vertices
// welded by position) is matched by as many b -> a. Then the signed crossings of any ray give the
// same winding number; boxes merged into one mesh, touching or overlapping, still cancel.
bool mesh_is_closed(const Mesh& m) {
  // Welded on a grid of 1e-5 of the mesh's size: a sphere's seam repeats its vertices with
  // another texture coordinate, a rounding apart.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& q : m.positions) lo = glm::min(lo, q), hi = glm::max(hi, q);
  const float cell = std::max(1e-5f * glm::length(hi - lo), 1e-12f);
  std::unordered_map<uint64_t, uint32_t> weld;
  std::vector<uint32_t> id(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 g = glm::round((m.positions[i] - lo) / cell);
    const uint64_t key = uint64_t(g.x) | uint64_t(g.y) << 21 | uint64_t(g.z) << 42;
    id[i] = weld.emplace(key, uint32_t(weld.size())).first->second;
  }
  std::unordered_map<uint64_t, int> balance;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = id[m.indices[t + e]], b = id[m.indices[t + (e + 1) % 3]];
      if (a == b) continue;
      if (a < b) ++balance[uint64_t(a) << 32 | b];
      else --balance[uint64_t(b) << 32 | a];
    }
  }
  for (const auto& [edge, n] : balance) {
    if (n != 0) return false;
  }
  return true;
}

}  // namespace

SceneRaycaster::SceneRaycaster(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");
  impl_->scene = rtcNewScene(impl_->device);
  for (const Object& o : scene.objects) {
    const Mesh& m = scene.meshes[o.mesh];
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3 w = glm::vec3(o.world * glm::vec4(m.positions[i], 1.0f));
      v[3 * i] = w.x, v[3 * i + 1] = w.y, v[3 * i + 2] = w.z;
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.indices.size() / 3));
    for (size_t i = 0; i < m.indices.size(); ++i) idx[i] = m.indices[i];
    rtcCommitGeometry(g);
    rtcAttachGeometry(impl_->scene, g);
    rtcReleaseGeometry(g);
  }
  std::vector<int8_t> closed(scene.meshes.size(), -1);
  for (const Object& o : scene.objects) {
    if (closed[o.mesh] < 0) closed[o.mesh] = mesh_is_closed(scene.meshes[o.mesh]) ? 1 : 0;
    impl_->closed = impl_->closed && closed[o.mesh] == 1;
  }
  // inside() gathers every crossing through the context's filter.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | RTC_SCENE_FLAG_ROBUST);
  rtcCommitScene(impl_->scene);
}

SceneRaycaster::~SceneRaycaster() {
  rtcReleaseScene(impl_->scene);
  rtcReleaseDevice(impl_->device);
}

namespace {

// An intersection context that records every crossing and rejects it, so that one traversal
// visits them all: faces that coincide (a wall's top under the roof of the same mesh, a box
// standing on another) are crossed at the same distance, and a walk that steps past each nearest
// hit counts one of them and reads the parity wrong over a whole prism of points behind them.
struct Crossing {
  unsigned object, triangle;
  int sign;  // +1 leaving through the face (along its normal), -1 entering
  bool operator<(const Crossing& o) const {
    return object != o.object ? object < o.object : triangle < o.triangle;
  }
  bool operator==(const Crossing& o) const {
    return object == o.object && triangle == o.triangle;
  }
};

struct CrossingContext {
  RTCIntersectContext context;  // first: Embree hands this pointer back to the filter
  std::vector<Crossing> crossings, all;
};

void record_crossing(const RTCFilterFunctionNArguments* a) {
  auto* c = reinterpret_cast<CrossingContext*>(a->context);
  for (unsigned i = 0; i < a->N; ++i) {
    if (a->valid[i] == 0) continue;
    const float along = RTCHitN_Ng_x(a->hit, a->N, i) * RTCRayN_dir_x(a->ray, a->N, i) +
                        RTCHitN_Ng_y(a->hit, a->N, i) * RTCRayN_dir_y(a->ray, a->N, i) +
                        RTCHitN_Ng_z(a->hit, a->N, i) * RTCRayN_dir_z(a->ray, a->N, i);
    // Embree's geometric normal faces away from a counter-clockwise front face: opposite GL's.
    c->crossings.push_back({RTCHitN_geomID(a->hit, a->N, i), RTCHitN_primID(a->hit, a->N, i),
                            along < 0.0f ? 1 : -1});
    a->valid[i] = 0;
  }
}

// Every crossing of the ray from p along dir, each triangle once, into c.crossings.
void gather_crossings(RTCScene scene, CrossingContext& c, const glm::vec3& p,
                      const glm::vec3& dir) {
  c.crossings.clear();
  rtcInitIntersectContext(&c.context);
  c.context.filter = record_crossing;
  RTCRayHit rh = ray_hit(p, dir, 0.0f, std::numeric_limits<float>::infinity());
  rtcIntersect1(scene, &c.context, &rh);
  // A triangle the hierarchy holds in two leaves is reported twice; it is crossed once.
  std::sort(c.crossings.begin(), c.crossings.end());
  c.crossings.erase(std::unique(c.crossings.begin(), c.crossings.end()), c.crossings.end());
}

// Whether some object's mean winding number over `rays` rays, from crossings sorted by object,
// reaches one half.
bool any_winding(const std::vector<Crossing>& crossings, int rays) {
  for (size_t i = 0; i < crossings.size();) {
    int w = 0;
    size_t j = i;
    for (; j < crossings.size() && crossings[j].object == crossings[i].object; ++j)
      w += crossings[j].sign;
    if (2 * std::abs(w) >= rays) return true;  // |mean| >= 1/2: either orientation
    i = j;
  }
  return false;
}

// Directions for the winding number of an open mesh: a Fibonacci sphere, turned off the axes.
constexpr int kOpenMeshRays = 16;
const std::vector<glm::vec3>& open_mesh_directions() {
  static const std::vector<glm::vec3> dirs = [] {
    std::vector<glm::vec3> d;
    const float golden = 2.39996323f;
    for (int k = 0; k < kOpenMeshRays; ++k) {
      const float z = 1.0f - (2.0f * k + 1.0f) / kOpenMeshRays;
      const float r = std::sqrt(1.0f - z * z), a = golden * k + 0.3719f;
      d.push_back(glm::normalize(glm::vec3(r * std::cos(a) + 0.0131f * z, r * std::sin(a), z)));
    }
    return d;
  }();
  return dirs;
}

}  // namespace

bool SceneRaycaster::inside(const glm::vec3& p) const {
  // Closed meshes: one ray's signed crossings are the winding number. An irrational-looking
  // direction avoids edges.
  static const glm::vec3 dir = glm::normalize(glm::vec3(0.5773f, 0.6123f, 0.5404f));
  if (impl_->closed) return inside_along(p, dir);
  // An open mesh bounds no volume, and one ray's answer depends on its direction. Its
  // generalised winding number (Jacobson et al. 2013: the solid angle it subtends over 4 pi) is
  // the mean of the signed crossings over all directions; here over 16, inside from one half.
  thread_local CrossingContext c;
  c.all.clear();
  for (const glm::vec3& d : open_mesh_directions()) {
    gather_crossings(impl_->scene, c, p, d);
    c.all.insert(c.all.end(), c.crossings.begin(), c.crossings.end());
  }
  std::stable_sort(c.all.begin(), c.all.end(),
                   [](const Crossing& a, const Crossing& b) { return a.object < b.object; });
  return any_winding(c.all, kOpenMeshRays);
}

bool SceneRaycaster::inside_along(const glm::vec3& p, const glm::vec3& dir) const {
  thread_local CrossingContext c;
  gather_crossings(impl_->scene, c, p, dir);
  return any_winding(c.crossings, 1);
}

bool SceneRaycaster::closed() const { return impl_->closed; }

SceneRaycaster::Hit SceneRaycaster::cast(const glm::vec3& org, const glm::vec3& dir, float tnear,
                                         float tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = ray_hit(org, dir, tnear, tfar);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  Hit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.t = rh.ray.tfar;
  h.object = static_cast<int>(rh.hit.geomID);
  h.normal = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  return h;
}

bool SceneRaycaster::occluded(const glm::vec3& org, const glm::vec3& dir, float tnear,
                              float tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = ray_hit(org, dir, tnear, tfar).ray;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

Aov ao_truth(const Scene& scene, const FramePlan& plan, const Aov& depth, float radius,
             int samples) {
  const SceneRaycaster caster(scene);
  const int w = plan.width, h = plan.height;
  Aov out{1, std::vector<float>(static_cast<size_t>(w) * h, 0.5f)};
  const glm::mat4 to_world = glm::inverse(plan.view);
  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        const float z = depth.data[size_t(y) * w + x];
        if (z <= 0.0f) continue;
        const glm::vec4 v = plan.inverse_projection *
                            glm::vec4((x + 0.5f) / w * 2 - 1, 1 - (y + 0.5f) / h * 2, 1, 1);
        const glm::vec3 dir = glm::vec3(v) / v.w;
        const glm::vec3 p = glm::vec3(to_world * glm::vec4(dir * (z / -dir.z), 1.0f));
        const glm::vec3 shift(halton(uint32_t(y * w + x) + 7, 7),
                              halton(uint32_t(y * w + x) + 7, 11),
                              halton(uint32_t(y * w + x) + 7, 13));
        int in = 0;
        for (int i = 0; i < samples; ++i)
          in += caster.inside(
              p + radius * unit_ball_point(glm::fract(glm::vec3(halton(uint32_t(i) + 1, 2),
                                                                halton(uint32_t(i) + 1, 3),
                                                                halton(uint32_t(i) + 1, 5)) +
                                                      shift)));
        out.data[size_t(y) * w + x] = float(in) / float(samples);
      }
    }
  };
  const int threads = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(rows, h * t / threads, h * (t + 1) / threads);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace twinlight::core
