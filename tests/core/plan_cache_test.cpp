// PlanCache (core/plan/plan_cache.hpp): a plan made with the cache equals, field by field and
// exactly, the plan made without it (the legacy batches included), across frames that change
// nothing, a camera move, a moved, repainted or cookie-toggled object, a turned sun, another rig,
// other meshes and another scene given to the same cache. The reference plans share the cascades' alternation through their own ShadowCasterCache, fed the
// same frames, so both sides alternate alike.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/base/object_bounds_cache.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/plan/plan_cache.hpp"
#include "core/scene_io/builtin_scene.hpp"
#include "core/sh/lookup_table_cache.hpp"
#include "core/shadows/legacy_scene_box_cache.hpp"

namespace twinlight::core {
namespace {

// Exact equality of plain values made of floats (bit for bit: -0 is not +0).
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

#define EXPECT_BITS(a, b) EXPECT_TRUE(same_bits(a, b)) << #a

void expect_same_lut(const SphereLut& a, const SphereLut& b, const char* name) {
  EXPECT_EQ(a.size, b.size) << name;
  EXPECT_EQ(a.rgba, b.rgba) << name;
  EXPECT_BITS(a.lo, b.lo) << name;
  EXPECT_BITS(a.scale, b.scale) << name;
}

void expect_same_cube(const SunCube& a, const SunCube& b, const char* name) {
  EXPECT_EQ(a.size, b.size) << name;
  EXPECT_EQ(a.rgba, b.rgba) << name;
  EXPECT_BITS(a.gain, b.gain) << name;
}

void expect_same_draw(const DrawItem& a, const DrawItem& b, size_t d) {
  EXPECT_EQ(a.object, b.object) << d;
  EXPECT_EQ(a.mesh, b.mesh) << d;
  EXPECT_BITS(a.model, b.model) << d;
  EXPECT_BITS(a.model_view, b.model_view) << d;
  EXPECT_BITS(a.normal_view, b.normal_view) << d;
  EXPECT_BITS(a.albedo, b.albedo) << d;
  EXPECT_EQ(a.texture, b.texture) << d;
  EXPECT_EQ(a.shadow_cookie, b.shadow_cookie) << d;
  EXPECT_EQ(a.main_visible, b.main_visible) << d;
  EXPECT_BITS(a.query_box_view, b.query_box_view) << d;
  EXPECT_EQ(a.query, b.query) << d;
  EXPECT_EQ(a.occluder, b.occluder) << d;
}

void expect_same_cascade(const ShadowCascadePlan& a, const ShadowCascadePlan& b) {
  EXPECT_BITS(a.view_projection, b.view_projection);
  EXPECT_BITS(a.view_to_shadow, b.view_to_shadow);
  EXPECT_BITS(a.near_split, b.near_split);
  EXPECT_BITS(a.far_split, b.far_split);
  EXPECT_BITS(a.texel_world, b.texel_world);
  EXPECT_BITS(a.radius, b.radius);
  EXPECT_BITS(a.bias_min, b.bias_min);
  EXPECT_BITS(a.bias_max, b.bias_max);
  EXPECT_BITS(a.static_bias, b.static_bias);
  EXPECT_EQ(a.casters, b.casters);
  EXPECT_EQ(a.culled_this_frame, b.culled_this_frame);
  EXPECT_EQ(a.drawn, b.drawn);
  EXPECT_EQ(a.removed_frustum, b.removed_frustum);
  EXPECT_EQ(a.removed_contribution, b.removed_contribution);
  EXPECT_EQ(a.removed_alternation, b.removed_alternation);
  EXPECT_EQ(a.stale_handles, b.stale_handles);
}

// Every field of the plan but the shadows' cull_ms (a time) and the SSAO plan (made from the
// settings and projection alone, the same code either way).
void expect_same_plan(const FramePlan& a, const FramePlan& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_BITS(a.view, b.view);
  EXPECT_BITS(a.projection, b.projection);
  EXPECT_BITS(a.view_projection, b.view_projection);
  EXPECT_BITS(a.inverse_projection, b.inverse_projection);
  EXPECT_BITS(a.near, b.near);
  EXPECT_BITS(a.far, b.far);
  EXPECT_BITS(a.exposure, b.exposure);
  EXPECT_BITS(a.light_sh_view, b.light_sh_view);
  EXPECT_BITS(a.dark_sh_view, b.dark_sh_view);
  EXPECT_BITS(a.light_poly_view, b.light_poly_view);
  EXPECT_BITS(a.dark_poly_view, b.dark_poly_view);
  EXPECT_BITS(a.sun_dir_view, b.sun_dir_view);
  EXPECT_BITS(a.sun_radiance, b.sun_radiance);

  ASSERT_EQ(a.volumes.size(), b.volumes.size());
  for (size_t v = 0; v < a.volumes.size(); ++v) {
    EXPECT_EQ(a.volumes[v].shape, b.volumes[v].shape);
    EXPECT_BITS(a.volumes[v].proxy_model_view, b.volumes[v].proxy_model_view);
    EXPECT_BITS(a.volumes[v].view_to_volume, b.volumes[v].view_to_volume);
    EXPECT_BITS(a.volumes[v].falloff_start, b.volumes[v].falloff_start);
  }
  ASSERT_EQ(a.vertex_blend.size(), b.vertex_blend.size());
  EXPECT_EQ(a.vertex_blend.filled(), b.vertex_blend.filled());
  for (size_t d = 0; d < a.vertex_blend.size(); ++d) {
    const std::vector<float>&x = a.vertex_blend[d], &y = b.vertex_blend[d];
    ASSERT_EQ(x.size(), y.size()) << d;
    EXPECT_TRUE(x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0) << d;
  }

  EXPECT_EQ(a.shadows.enabled, b.shadows.enabled);
  EXPECT_EQ(a.shadows.resolution, b.shadows.resolution);
  EXPECT_EQ(a.shadows.pancake, b.shadows.pancake);
  EXPECT_BITS(a.shadows.pcf_weights, b.shadows.pcf_weights);
  ASSERT_EQ(a.shadows.cascades.size(), b.shadows.cascades.size());
  for (size_t c = 0; c < a.shadows.cascades.size(); ++c)
    expect_same_cascade(a.shadows.cascades[c], b.shadows.cascades[c]);

  const LegacyShadowPlan &la = a.legacy_shadow, &lb = b.legacy_shadow;
  EXPECT_EQ(la.enabled, lb.enabled);
  EXPECT_EQ(la.resolution, lb.resolution);
  EXPECT_BITS(la.world_to_light, lb.world_to_light);
  EXPECT_BITS(la.view_to_texture, lb.view_to_texture);
  EXPECT_BITS(la.texgen_planes, lb.texgen_planes);
  ASSERT_EQ(la.tap_planes.size(), lb.tap_planes.size());
  for (size_t t = 0; t < la.tap_planes.size(); ++t) EXPECT_BITS(la.tap_planes[t], lb.tap_planes[t]);
  EXPECT_BITS(la.texel_world, lb.texel_world);
  EXPECT_BITS(la.depth_range, lb.depth_range);
  EXPECT_BITS(la.polygon_offset_factor, lb.polygon_offset_factor);
  EXPECT_BITS(la.polygon_offset_units, lb.polygon_offset_units);

  EXPECT_EQ(a.drop_shadow.enabled, b.drop_shadow.enabled);
  EXPECT_EQ(a.drop_shadow.receivers, b.drop_shadow.receivers);
  EXPECT_BITS(a.drop_shadow.box_model_view, b.drop_shadow.box_model_view);
  EXPECT_EQ(a.drop_shadow.screen_rect, b.drop_shadow.screen_rect);

  expect_same_lut(a.ambient_lut_aov, b.ambient_lut_aov, "ambient_lut_aov");
  expect_same_lut(a.ambient_lut_color, b.ambient_lut_color, "ambient_lut_color");
  expect_same_lut(a.dark_lut_aov, b.dark_lut_aov, "dark_lut_aov");
  expect_same_lut(a.dark_lut_color, b.dark_lut_color, "dark_lut_color");
  EXPECT_BITS(a.color_lut_gain, b.color_lut_gain);
  EXPECT_BITS(a.direct_aov_gain, b.direct_aov_gain);
  expect_same_cube(a.sun_cube_color, b.sun_cube_color, "sun_cube_color");
  expect_same_cube(a.sun_cube_aov, b.sun_cube_aov, "sun_cube_aov");
  EXPECT_EQ(a.sun_combiner_scale, b.sun_combiner_scale);
  expect_same_cube(a.lit_cube.table, b.lit_cube.table, "lit_cube");
  EXPECT_EQ(a.lit_cube.scale, b.lit_cube.scale);

  const LegacyBatchPlan &ba = a.legacy_batches, &bb = b.legacy_batches;
  ASSERT_EQ(ba.batches == nullptr, bb.batches == nullptr);
  if (ba.batches) {
    EXPECT_EQ(ba.batches->batch_of_object, bb.batches->batch_of_object);
    ASSERT_EQ(ba.batches->batches.size(), bb.batches->batches.size());
    for (size_t k = 0; k < ba.batches->batches.size(); ++k) {
      const StaticBatch &x = ba.batches->batches[k], &y = bb.batches->batches[k];
      EXPECT_EQ(x.material, y.material) << k;
      EXPECT_EQ(x.objects, y.objects) << k;
      EXPECT_TRUE(x.geometry.positions == y.geometry.positions) << k;
    }
  }
  ASSERT_EQ(ba.main.size(), bb.main.size());
  for (size_t d = 0; d < ba.main.size(); ++d) expect_same_draw(ba.main[d], bb.main[d], d);
  EXPECT_EQ(ba.sun_map, bb.sun_map);
  EXPECT_EQ(ba.sun_map_removed_contribution, bb.sun_map_removed_contribution);

  ASSERT_EQ(a.draws.size(), b.draws.size());
  for (size_t d = 0; d < a.draws.size(); ++d) expect_same_draw(a.draws[d], b.draws[d], d);
  EXPECT_EQ(a.main_culling.drawn, b.main_culling.drawn);
  EXPECT_EQ(a.main_culling.removed_frustum, b.main_culling.removed_frustum);
  EXPECT_EQ(a.main_culling.removed_contribution, b.main_culling.removed_contribution);
  EXPECT_EQ(a.main_culling.occluders, b.main_culling.occluders);
  EXPECT_EQ(a.occlusion, b.occlusion);
  EXPECT_EQ(a.submission, b.submission);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.meshes, b.meshes);
  EXPECT_EQ(a.textures, b.textures);
  EXPECT_EQ(a.geometry_revision, b.geometry_revision);
}

// One frame planned both ways: with the PlanCache, and without (its own alternation only).
struct TwoWays {
  PlanCache cache;
  ShadowCasterCache reference_alternation;
  PlanSettings settings;
  int frames = 0;

  void frame(const Scene& s, const Camera& camera, const std::string& what) {
    SCOPED_TRACE(what + " (frame " + std::to_string(frames++) + ")");
    const FramePlan cached = plan_frame(s, camera, settings, &cache);
    const FramePlan fresh = plan_frame(s, camera, settings, &reference_alternation);
    expect_same_plan(cached, fresh);
  }
};

Camera turned(Camera c, float deg) {
  const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(deg), glm::vec3(0, 1, 0));
  c.target = c.position + glm::vec3(r * glm::vec4(c.target - c.position, 0.0f));
  c.position += glm::vec3(0.3f, 0.0f, -0.2f);
  return c;
}

TEST(PlanCache, cached_plan_equals_the_uncached_one_across_camera_and_scene_changes) {
  for (const PlanTarget target : {PlanTarget::kBoth, PlanTarget::kLegacy, PlanTarget::kModern}) {
    SCOPED_TRACE(int(target));
    Scene town = make_builtin_scene("town?blocks=12").value();
    TwoWays w;
    w.settings.target = target;
    w.frame(town, town.camera, "first frame");
    w.frame(town, town.camera, "nothing changed");
    w.frame(town, town.camera, "nothing changed again");
    const Camera moved = turned(town.camera, 7.0f);
    w.frame(town, moved, "camera moved and turned");
    w.frame(town, moved, "camera still");
    town.objects[5].world = glm::translate(town.objects[5].world, glm::vec3(0.5f, 0.0f, 0.25f));
    w.frame(town, moved, "one object moved");
    town.objects[9].mesh = town.objects[8].mesh;
    w.frame(town, moved, "one object's mesh swapped");
    // The legacy batches follow what a revision bump does not announce either.
    ASSERT_GT(town.materials.size(), 1u);
    town.objects[3].material = (town.objects[3].material + 1) % int(town.materials.size());
    w.frame(town, moved, "one object repainted");
    town.objects[4].shadow_cookie = !town.objects[4].shadow_cookie;
    w.frame(town, moved, "one object's shadow cookie toggled");
    town.sun.from = glm::normalize(town.sun.from + glm::vec3(0.1f, 0.0f, 0.0f));
    w.frame(town, moved, "sun turned");
    town.light_rig.axes[RigDesc::kPosY] += glm::vec3(0.2f);
    w.frame(town, moved, "light rig changed");
    town.meshes[0].bounds.max += glm::vec3(0.5f);
    ++town.geometry_revision;
    w.frame(town, moved, "a mesh's bounds grew");
    town.objects.pop_back();
    w.frame(town, moved, "an object removed");

    // Another scene through the same cache (volumes and a drop shadow), then the first again.
    const Scene room = make_builtin_scene("default").value();
    w.frame(room, room.camera, "another scene");
    w.frame(room, turned(room.camera, -4.0f), "another scene, camera turned");
    w.frame(town, moved, "the first scene again");
  }
}

TEST(PlanCache, a_scene_copied_and_then_moved_is_not_taken_for_the_original) {
  // A copy keeps the geometry revision: only its objects tell the two apart.
  const Scene a = make_builtin_scene("town?blocks=4").value();
  Scene b = a;
  for (Object& o : b.objects) o.world = glm::translate(glm::mat4(1.0f), glm::vec3(3, 0, 1)) * o.world;
  TwoWays w;
  w.frame(a, a.camera, "original");
  w.frame(b, a.camera, "copy, every object moved");
  w.frame(a, a.camera, "original again");
}

TEST(PlanCache, legacy_frames_between_modern_ones_see_every_object_that_moved) {
  // The legacy scene box is kept from the objects that moved in one update: a modern frame in
  // between (which does not look at it) must not make it miss a move.
  Scene town = make_builtin_scene("town?blocks=6").value();
  TwoWays w;
  w.settings.target = PlanTarget::kLegacy;
  w.frame(town, town.camera, "legacy");
  // The highest object moves up: the scene's light-space box changes.
  size_t top = 0;
  for (size_t i = 0; i < town.objects.size(); ++i)
    if (town.objects[i].world[3].y > town.objects[top].world[3].y) top = i;
  town.objects[top].world[3].y += 20.0f;
  w.settings.target = PlanTarget::kModern;
  w.frame(town, town.camera, "modern, top object moved");
  town.objects[0].world[3].x += 1.0f;
  w.settings.target = PlanTarget::kLegacy;
  w.frame(town, town.camera, "legacy, another object moved");
}

TEST(ObjectBoundsCache, bounds_equal_object_bounds_and_moves_are_listed) {
  Scene s = make_builtin_scene("town?blocks=3").value();
  ObjectBoundsCache cache;
  const auto expect_exact = [&](const BoundsSoA& got) {
    const BoundsSoA want = object_bounds(s);
    EXPECT_EQ(got.cx, want.cx);
    EXPECT_EQ(got.cy, want.cy);
    EXPECT_EQ(got.cz, want.cz);
    EXPECT_EQ(got.radius, want.radius);
    EXPECT_EQ(got.min_x, want.min_x);
    EXPECT_EQ(got.min_y, want.min_y);
    EXPECT_EQ(got.min_z, want.min_z);
    EXPECT_EQ(got.max_x, want.max_x);
    EXPECT_EQ(got.max_y, want.max_y);
    EXPECT_EQ(got.max_z, want.max_z);
  };
  expect_exact(cache.update(s));
  EXPECT_TRUE(cache.rebuilt());
  const uint64_t v = cache.version();
  expect_exact(cache.update(s));
  EXPECT_FALSE(cache.rebuilt());
  EXPECT_TRUE(cache.moved().empty());
  EXPECT_EQ(cache.version(), v);
  s.objects[2].world[3].z += 2.0f;
  expect_exact(cache.update(s));
  EXPECT_EQ(cache.moved(), std::vector<uint32_t>{2});
  EXPECT_EQ(cache.version(), v + 1);
  ++s.geometry_revision;
  expect_exact(cache.update(s));
  EXPECT_TRUE(cache.rebuilt());
}

TEST(LookupTableCache, bakes_again_only_when_an_input_changes) {
  const Scene s = make_builtin_scene("default").value();
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  LookupTableCache cache;
  const Sh9 dark = sh_pad9(p.dark_sh_view);
  cache.sphere_luts(p.light_sh_view, dark, 32, 0.5f);
  cache.sphere_luts(p.light_sh_view, dark, 32, 0.5f);
  EXPECT_EQ(cache.bakes(), 1);
  Sh9 nudged = p.light_sh_view;
  nudged[3].g = std::nextafter(nudged[3].g, 1e9f);  // one ulp: a different input
  const SphereLutSet& t = cache.sphere_luts(nudged, dark, 32, 0.5f);
  EXPECT_EQ(cache.bakes(), 2);
  EXPECT_EQ(t.light_range.rgba, bake_sphere_lut_set(nudged, dark, 32, 0.5f).light_range.rgba);
  cache.sun_cubes(p.sun_dir_view, p.sun_radiance, 1.0f, 0.5f, 16);
  const std::array<SunCube, 2>& cubes = cache.sun_cubes(p.sun_dir_view, p.sun_radiance, 1.0f, 0.5f, 16);
  EXPECT_EQ(cache.bakes(), 3);
  EXPECT_EQ(cubes[0].rgba, bake_sun_cube(p.sun_dir_view, p.sun_radiance, 1.0f, 16).rgba);
  EXPECT_EQ(cubes[1].rgba, bake_sun_cube(p.sun_dir_view, p.sun_radiance, 0.5f, 16).rgba);
  const std::array<SunCube, 2>& small = cache.sun_cubes(p.sun_dir_view, p.sun_radiance, 1.0f, 0.5f, 8);
  EXPECT_EQ(cache.bakes(), 4);
  EXPECT_EQ(small[1].rgba, bake_sun_cube(p.sun_dir_view, p.sun_radiance, 0.5f, 8).rgba);
  // A new size of sphere table: its basis is made again, and the bytes are the plain bake's.
  const SphereLutSet& big = cache.sphere_luts(p.light_sh_view, dark, 64, 0.5f);
  EXPECT_EQ(cache.bakes(), 5);
  const SphereLutSet plain = bake_sphere_lut_set(p.light_sh_view, dark, 64, 0.5f);
  EXPECT_EQ(big.light_range.rgba, plain.light_range.rgba);
  EXPECT_EQ(big.dark_gain.rgba, plain.dark_gain.rgba);
  // The lit cube: once for the same inputs, again for a new exposure, at the plain bake's bytes.
  cache.lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, 1.0f, 16);
  cache.lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, 1.0f, 16);
  EXPECT_EQ(cache.bakes(), 6);
  const LitCube& lit = cache.lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, 0.8f, 16);
  EXPECT_EQ(cache.bakes(), 7);
  EXPECT_EQ(lit.table.rgba, bake_lit_cube(p.light_sh_view, p.sun_dir_view, p.sun_radiance, 0.8f,
                                          16, sun_cube_directions(16))
                                .table.rgba);
}

}  // namespace
}  // namespace twinlight::core
