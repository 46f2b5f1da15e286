#include "core/reference/ao_truth.hpp"

#include "core/base/low_discrepancy.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace twinlight::core {

struct SceneRaycaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  unsigned geometries = 0;
};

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
    ++impl_->geometries;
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
struct CrossingContext {
  RTCIntersectContext context;  // first: Embree hands this pointer back to the filter
  std::vector<std::pair<unsigned, unsigned>> crossings;  // (object, triangle)
};

void record_crossing(const RTCFilterFunctionNArguments* a) {
  auto* c = reinterpret_cast<CrossingContext*>(a->context);
  for (unsigned i = 0; i < a->N; ++i) {
    if (a->valid[i] == 0) continue;
    c->crossings.emplace_back(RTCHitN_geomID(a->hit, a->N, i), RTCHitN_primID(a->hit, a->N, i));
    a->valid[i] = 0;
  }
}

}  // namespace

bool SceneRaycaster::inside(const glm::vec3& p) const {
  // An irrational-looking direction avoids edges.
  static const glm::vec3 dir = glm::normalize(glm::vec3(0.5773f, 0.6123f, 0.5404f));
  return inside_along(p, dir);
}

bool SceneRaycaster::inside_along(const glm::vec3& p, const glm::vec3& dir) const {
  thread_local CrossingContext c;
  c.crossings.clear();
  rtcInitIntersectContext(&c.context);
  c.context.filter = record_crossing;
  RTCRayHit rh{};
  rh.ray.org_x = p.x, rh.ray.org_y = p.y, rh.ray.org_z = p.z;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &c.context, &rh);
  // A triangle the hierarchy holds in two leaves is reported twice; it is crossed once.
  std::sort(c.crossings.begin(), c.crossings.end());
  c.crossings.erase(std::unique(c.crossings.begin(), c.crossings.end()), c.crossings.end());
  for (size_t i = 0; i < c.crossings.size();) {
    size_t j = i;
    while (j < c.crossings.size() && c.crossings[j].first == c.crossings[i].first) ++j;
    if ((j - i) % 2 == 1) return true;  // inside this object
    i = j;
  }
  return false;
}

SceneRaycaster::Hit SceneRaycaster::cast(const glm::vec3& org, const glm::vec3& dir, float tnear,
                                         float tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.mask = ~0u;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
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
  RTCRay r{};
  r.org_x = org.x, r.org_y = org.y, r.org_z = org.z;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z;
  r.tnear = tnear;
  r.tfar = tfar;
  r.mask = ~0u;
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
