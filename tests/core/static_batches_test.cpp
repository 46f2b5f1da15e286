// The legacy batches (core/plan/static_batches.hpp): every object in one place, merged geometry
// that is its members' placed in the world, the objects that must keep their own lists, the
// per-revision cache, and culling whole batches (core/plan/batch_culling.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/plan/batch_eligibility.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/plan/static_batch_cache.hpp"
#include "core/scene_io/builtin_scene.hpp"

using namespace twinlight;

namespace {

TEST(StaticBatches, town_members_are_merged_once_in_world_space) {
  const core::Scene town = core::make_town_scene(16).value();
  const core::StaticBatches s = core::build_static_batches(town, {});
  ASSERT_FALSE(s.batches.empty());
  std::vector<int> seen(town.objects.size(), 0);
  for (size_t b = 0; b < s.batches.size(); ++b) {
    const core::StaticBatch& batch = s.batches[b];
    EXPECT_GE(batch.objects.size(), 2u);
    size_t vertices = 0, indices = 0;
    for (int i : batch.objects) {
      ++seen[size_t(i)];
      EXPECT_EQ(s.batch_of_object[size_t(i)], int(b));
      const core::Object& o = town.objects[size_t(i)];
      EXPECT_EQ(o.material, batch.material);
      const core::Mesh& m = town.meshes[size_t(o.mesh)];
      // The member's first vertex, placed.
      const glm::vec3 p = glm::vec3(o.world * glm::vec4(m.positions[0], 1.0f));
      EXPECT_EQ(batch.geometry.positions[vertices], p);
      vertices += m.positions.size();
      indices += m.indices.size();
    }
    EXPECT_EQ(batch.geometry.positions.size(), vertices);
    EXPECT_EQ(batch.geometry.normals.size(), vertices);
    EXPECT_EQ(batch.geometry.indices.size(), indices);
  }
  for (size_t i = 0; i < town.objects.size(); ++i)
    EXPECT_EQ(seen[i] > 0, s.batched(int(i))) << i;
  EXPECT_EQ(s.bounds.size(), s.batches.size());
}

TEST(StaticBatches, hero_drop_receivers_cookies_and_volume_objects_keep_their_own_lists) {
  core::Scene scene = core::make_builtin_scene("default").value();
  ASSERT_TRUE(scene.drop_shadow.has_value());
  const std::vector<core::OwnList> own = core::own_list_reasons(scene);
  EXPECT_EQ(own[size_t(scene.find_object(scene.drop_shadow->node))],
            core::OwnList::kDropShadowCaster);
  const core::FramePlan plan = core::plan_frame(scene, scene.camera, {});
  for (int r : plan.drop_shadow.receivers)
    EXPECT_EQ(own[size_t(r)], core::OwnList::kDropShadowReceiver);
  // Exactly the draws that get a per-vertex blend are the volume ones (or hero, receiver).
  for (size_t d = 0; d < plan.draws.size(); ++d) {
    if (!plan.vertex_blend[d].empty()) {
      EXPECT_NE(own[d], core::OwnList::kNo) << d;
    }
  }
  const core::StaticBatches s = core::build_static_batches(scene, {});
  size_t free = 0;
  while (free < own.size() && own[free] != core::OwnList::kNo) ++free;
  ASSERT_LT(free, own.size());
  scene.objects[free].shadow_cookie = true;
  EXPECT_EQ(core::own_list_reasons(scene)[free], core::OwnList::kShadowCookie);
  for (size_t i = 0; i < own.size(); ++i) {
    if (own[i] != core::OwnList::kNo) {
      EXPECT_FALSE(s.batched(int(i)));
    }
  }
}

TEST(StaticBatches, built_once_per_geometry_revision) {
  core::Scene town = core::make_town_scene(4).value();
  const auto a = core::cached_static_batches(town, {});
  EXPECT_EQ(core::cached_static_batches(town, {}), a);
  ++town.geometry_revision;
  const auto b = core::cached_static_batches(town, {});
  EXPECT_NE(b, a);
  EXPECT_EQ(b->geometry_revision, town.geometry_revision);
}

TEST(StaticBatches, an_object_moved_or_repainted_without_a_revision_bump_is_rebatched) {
  core::Scene town = core::make_town_scene(4).value();
  const auto a = core::cached_static_batches(town, {});
  // Move the first merged object 3 m up, revision untouched: the batch holding it must follow.
  int moved = -1;
  for (size_t i = 0; i < town.objects.size() && moved < 0; ++i) {
    if (a->batched(int(i))) moved = int(i);
  }
  ASSERT_GE(moved, 0);
  town.objects[moved].world[3].y += 3.0f;
  const auto b = core::cached_static_batches(town, {});
  ASSERT_NE(b, a) << "a stale batch would draw the object where it was";
  // What the cache gives is what a fresh build of the moved town gives.
  const core::StaticBatches fresh = core::build_static_batches(town, {});
  const int k = b->batch_of_object[size_t(moved)];
  ASSERT_GE(k, 0);
  EXPECT_EQ(b->batches[size_t(k)].geometry.positions, fresh.batches[size_t(k)].geometry.positions);
  EXPECT_NE(b->batches[size_t(k)].geometry.positions,
            a->batches[size_t(a->batch_of_object[size_t(moved)])].geometry.positions);
  // A new material index alone rebatches too.
  town.objects[moved].material = (town.objects[moved].material + 1) % int(town.materials.size());
  EXPECT_NE(core::cached_static_batches(town, {}), b);
}

TEST(StaticBatches, frames_cull_whole_batches_and_can_turn_batching_off) {
  const core::Scene town = core::make_town_scene(64).value();
  core::PlanSettings ps;
  ps.target = core::PlanTarget::kLegacy;
  core::Camera cam = town.camera;
  cam.target = cam.position + glm::vec3(-1, 0, -1);  // looking away from the town
  const core::FramePlan away = core::plan_frame(town, cam, ps);
  ASSERT_TRUE(away.legacy_batches.batches);
  const core::FramePlan seen = core::plan_frame(town, town.camera, ps);
  EXPECT_EQ(seen.legacy_batches.batches, away.legacy_batches.batches);
  EXPECT_LT(away.legacy_batches.main.size(), seen.legacy_batches.main.size());
  EXPECT_GT(seen.legacy_batches.main.size(), 0u);
  EXPECT_GT(seen.legacy_batches.sun_map.size(), 0u);
  // A kept batch carries its material's state, under the view.
  for (const core::DrawItem& d : seen.legacy_batches.main) {
    const core::StaticBatch& b = seen.legacy_batches.batches->batches[size_t(d.mesh)];
    EXPECT_EQ(d.albedo, town.materials[size_t(b.material)].base_color);
    EXPECT_EQ(d.model_view, seen.view);
    EXPECT_EQ(d.object, -1);
  }
  ps.legacy_batches.enabled = false;
  const core::FramePlan off = core::plan_frame(town, town.camera, ps);
  EXPECT_FALSE(off.legacy_batches.batches);
  EXPECT_TRUE(off.legacy_batches.main.empty());
  EXPECT_TRUE(off.legacy_batches.own_list(0));
}

// The sun map's depth batches hold every batched object once, placed as the material batches place
// it (the same positions, so the same depths), in octaves of radius and cells that grow with it.
TEST(StaticBatches, depth_batches_hold_every_batched_object_once_by_size_and_cell) {
  const core::Scene town = core::make_town_scene(16).value();
  const core::StaticBatches s = core::build_static_batches(town, {});
  ASSERT_FALSE(s.depth_batches.empty());
  EXPECT_EQ(s.depth_bounds.size(), s.depth_batches.size());
  std::vector<int> seen(town.objects.size(), 0);
  size_t triangles = 0, batch_triangles = 0;
  for (const core::StaticBatch& b : s.batches) batch_triangles += b.geometry.indices.size() / 3;
  for (const core::DepthBatch& d : s.depth_batches) {
    EXPECT_TRUE(d.geometry.normals.empty()) << "positions only";
    size_t vertices = 0;
    float largest = 0.0f;
    for (int i : d.objects) {
      ++seen[size_t(i)];
      const core::Object& o = town.objects[size_t(i)];
      const core::Mesh& m = town.meshes[size_t(o.mesh)];
      const core::Bounds w = core::transform_bounds(m.bounds, o.world);
      const float r = 0.5f * glm::length(w.max - w.min);
      EXPECT_EQ(int(std::floor(std::log2(r))), d.octave) << i;
      largest = std::max(largest, r);
      // Every vertex placed exactly as the member's material batch places it.
      const core::StaticBatch& b = s.batches[size_t(s.batch_of_object[size_t(i)])];
      size_t at = 0;
      for (int j : b.objects) {
        if (j == i) break;
        at += town.meshes[size_t(town.objects[size_t(j)].mesh)].positions.size();
      }
      for (size_t v = 0; v < m.positions.size(); ++v)
        ASSERT_EQ(d.geometry.positions[vertices + v], b.geometry.positions[at + v]) << i;
      vertices += m.positions.size();
    }
    EXPECT_EQ(d.member_radius, largest);
    EXPECT_EQ(d.geometry.positions.size(), vertices);
    triangles += d.geometry.indices.size() / 3;
  }
  for (size_t i = 0; i < town.objects.size(); ++i) EXPECT_EQ(seen[i], s.batched(int(i)) ? 1 : 0) << i;
  EXPECT_EQ(triangles, batch_triangles);
}

// The talk's contribution rule on the sun map: a depth batch is dropped exactly when its largest member,
// at the batch box's nearest point to the camera, spans fewer main-view pixels than the first
// cascade's threshold (5 px of a 720-line frame), and never with the threshold at 0.
TEST(StaticBatches, the_sun_map_leaves_out_depth_batches_whose_largest_member_spans_too_few_pixels) {
  const core::Scene town = core::make_town_scene(400).value();
  core::PlanSettings ps;
  ps.target = core::PlanTarget::kLegacy;
  const core::FramePlan on = core::plan_frame(town, town.camera, ps);
  ps.legacy_shadow.contribution_px = 0.0f;
  const core::FramePlan off = core::plan_frame(town, town.camera, ps);
  const core::LegacyBatchPlan &a = on.legacy_batches, &b = off.legacy_batches;
  EXPECT_EQ(b.sun_map_removed_contribution, 0);
  ASSERT_GT(a.sun_map_removed_contribution, 0);
  ASSERT_EQ(a.sun_map.size() + size_t(a.sun_map_removed_contribution), b.sun_map.size());
  const glm::vec3 eye = town.camera.position;
  const float ppu = float(ps.height) / (2.0f * std::tan(glm::radians(town.camera.fov_y_deg) * 0.5f));
  const float min_px = 5.0f * float(ps.height) / core::kContributionLines;
  size_t kept = 0;
  for (int k : b.sun_map) {
    const core::DepthBatch& batch = b.batches->depth_batches[size_t(k)];
    const glm::vec3 p = glm::clamp(eye, batch.geometry.bounds.min, batch.geometry.bounds.max);
    const float px = 2.0f * ppu * batch.member_radius / glm::length(p - eye);
    const bool in = std::find(a.sun_map.begin(), a.sun_map.end(), k) != a.sun_map.end();
    kept += in;
    // Away from the threshold's rounding, the rule decides.
    if (px > 1.01f * min_px) {
      EXPECT_TRUE(in) << k << " spans " << px << " px";
    } else if (px < 0.99f * min_px) {
      EXPECT_FALSE(in) << k << " spans " << px << " px";
    }
  }
  EXPECT_EQ(kept, a.sun_map.size());
  // The main view is not affected.
  EXPECT_EQ(a.main.size(), b.main.size());
}

}  // namespace
