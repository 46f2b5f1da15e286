#include "core/shadows/drop_shadow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace twinlight::core {
namespace {

constexpr float kStartAbove = 0.1f;  // metres above the node's lowest point the ray starts

// A vertical ray at (x, z) going down from y0 against triangle abc: the height of the hit.
std::optional<float> vertical_hit(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                  float x, float z, float y0) {
  const glm::vec2 p(x, z), pa(a.x, a.z), pb(b.x, b.z), pc(c.x, c.z);
  const float area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
  if (std::abs(area) < 1e-12f) return std::nullopt;  // a vertical triangle: no crossing
  const float u = ((pb.x - p.x) * (pc.y - p.y) - (pc.x - p.x) * (pb.y - p.y)) / area;
  const float v = ((pc.x - p.x) * (pa.y - p.y) - (pa.x - p.x) * (pc.y - p.y)) / area;
  const float w = 1.0f - u - v;
  if (u < 0.0f || v < 0.0f || w < 0.0f) return std::nullopt;
  const float y = u * a.y + v * b.y + w * c.y;
  if (y > y0) return std::nullopt;
  return y;
}

}  // namespace

std::optional<GroundHit> find_ground(const Scene& scene, int object) {
  if (object < 0 || object >= int(scene.objects.size())) return std::nullopt;
  const Object& node = scene.objects[object];
  const Bounds nb = transform_bounds(scene.meshes[node.mesh].bounds, node.world);
  const float x = nb.center().x, z = nb.center().z, y0 = nb.min.y + kStartAbove;
  std::optional<GroundHit> best;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (int(i) == object) continue;
    const Object& o = scene.objects[i];
    const Mesh& m = scene.meshes[o.mesh];
    const Bounds b = transform_bounds(m.bounds, o.world);
    if (x < b.min.x || x > b.max.x || z < b.min.z || z > b.max.z || b.min.y > y0) continue;
    if (best && b.max.y < best->point.y) continue;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const glm::vec3 p0 = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t]], 1.0f));
      const glm::vec3 p1 = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t + 1]], 1.0f));
      const glm::vec3 p2 = glm::vec3(o.world * glm::vec4(m.positions[m.indices[t + 2]], 1.0f));
      const std::optional<float> y = vertical_hit(p0, p1, p2, x, z, y0);
      if (!y || (best && *y <= best->point.y)) continue;
      glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
      if (n.y < 0.0f) n = -n;
      best = GroundHit{{x, *y, z}, n, int(i)};
    }
  }
  return best;
}

std::optional<DropShadowBox> build_drop_shadow_box(const Scene& scene, const DropShadowDesc& desc) {
  const int node = scene.find_object(desc.node);
  if (node < 0) return std::nullopt;
  const std::optional<GroundHit> ground = find_ground(scene, node);
  if (!ground) return std::nullopt;
  DropShadowBox box;
  box.caster = node;
  box.ground = *ground;
  box.width = desc.width;
  box.height = desc.height;
  // On a slope the ground under the footprint's corners lies lower than the centre: reach that
  // far (up to 45 degrees), no farther, so the thickness stays small (the talk's advice).
  const float ny = std::clamp(ground->normal.y, std::sqrt(0.5f), 1.0f);
  const float slope = std::sqrt(std::max(0.0f, 1.0f - ny * ny)) / ny;
  box.bottom_y = ground->point.y - kDropShadowBelow - 0.5f * std::sqrt(2.0f) * desc.width * slope;
  box.top_y = ground->point.y + desc.height;
  const glm::vec3 eye(ground->point.x, box.top_y, ground->point.z);
  const glm::mat4 look = glm::lookAt(eye, eye - glm::vec3(0, 1, 0), glm::vec3(0, 0, -1));
  const float h = 0.5f * desc.width;
  box.world_to_box = glm::ortho(-h, h, -h, h, 0.0f, box.top_y - box.bottom_y) * look;
  return box;
}

glm::mat4 texture_bias() {
  glm::mat4 b = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f));
  return glm::scale(b, glm::vec3(0.5f));
}

std::array<glm::vec4, 4> matrix_rows(const glm::mat4& m) {
  std::array<glm::vec4, 4> rows;
  for (int i = 0; i < 4; ++i) rows[i] = glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]);
  return rows;
}

DropShadowPlan plan_drop_shadow(const Scene& scene, const glm::mat4& view) {
  DropShadowPlan p;
  if (!scene.drop_shadow) return p;
  const std::optional<DropShadowBox> box = build_drop_shadow_box(scene, *scene.drop_shadow);
  if (!box) return p;
  p.enabled = true;
  p.box = *box;
  p.caster_mesh = scene.objects[box->caster].mesh;
  p.caster_model = scene.objects[box->caster].world;
  const float h = 0.5f * box->width;
  const glm::vec3 lo(box->ground.point.x - h, box->bottom_y, box->ground.point.z - h);
  const glm::vec3 hi(box->ground.point.x + h, box->top_y, box->ground.point.z + h);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (int(i) == box->caster) continue;
    const Bounds b =
        transform_bounds(scene.meshes[scene.objects[i].mesh].bounds, scene.objects[i].world);
    if (glm::all(glm::lessThanEqual(b.min, hi)) && glm::all(glm::lessThanEqual(lo, b.max)))
      p.receivers.push_back(int(i));
  }
  const glm::mat4 inv_view = glm::inverse(view);
  p.view_to_box = box->world_to_box * inv_view;
  p.box_model_view = view * glm::inverse(box->world_to_box);
  p.texgen_planes = matrix_rows(texture_bias() * p.view_to_box);
  // World planes y - bottom >= 0 and top - y >= 0, carried to eye space by the inverse view.
  p.clip_bottom_view = glm::transpose(inv_view) * glm::vec4(0, 1, 0, -box->bottom_y);
  p.clip_top_view = glm::transpose(inv_view) * glm::vec4(0, -1, 0, box->top_y);
  return p;
}

glm::ivec4 drop_shadow_screen_rect(const DropShadowPlan& p, const glm::mat4& projection,
                                   int width, int height) {
  const glm::ivec4 all(0, 0, width, height);
  if (!p.enabled) return all;
  const float g = 1.0f + 4.0f / float(std::max(p.resolution, 1));  // two texels of [-1, 1]
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (int c = 0; c < 8; ++c) {
    const glm::vec4 corner((c & 1) ? g : -g, (c & 2) ? g : -g, (c & 4) ? 1.0f : -1.0f, 1.0f);
    const glm::vec4 clip = projection * (p.box_model_view * corner);
    if (!(clip.w > 1e-6f) || clip.z < -clip.w) return all;  // behind the near plane
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  const glm::vec2 size{float(width), float(height)};
  // One pixel more each way: a pixel whose centre lies just outside may still be covered.
  const glm::vec2 a = glm::floor((lo * 0.5f + 0.5f) * size) - 1.0f;
  const glm::vec2 b = glm::ceil((hi * 0.5f + 0.5f) * size) + 1.0f;
  const glm::vec2 x0 = glm::clamp(a, glm::vec2(0.0f), size);
  const glm::vec2 x1 = glm::clamp(b, x0, size);
  return {int(x0.x), int(x0.y), int(x1.x), int(x1.y)};
}

}  // namespace twinlight::core
