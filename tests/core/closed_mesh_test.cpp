// Closed meshes (core/base/closed_mesh.hpp) and the cascades' casters drawn by their front faces
// alone (ShadowCascadePlan::front_faces_only): which meshes bound solids, and which casters the
// plan puts first.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/base/closed_mesh.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/scene_io/builtin_scene.hpp"
#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {
namespace {

Mesh reversed(Mesh m) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  return m;
}

Mesh quad() {
  Mesh m;
  m.positions = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
  m.normals.assign(4, glm::vec3(0, 1, 0));
  m.indices = {0, 2, 1, 0, 3, 2};
  compute_bounds(m);
  return m;
}

TEST(ClosedMesh, boxes_spheres_and_cylinders_bound_solids_across_their_seams) {
  EXPECT_TRUE(closed_outward(make_box({1, 2, 3})));
  // Split corners (a box's faces), a sphere's seam and poles, a cylinder's seam and caps: copies
  // of one position that differ in their last bits are one vertex.
  EXPECT_TRUE(closed_outward(make_uv_sphere(0.6f, 32, 20)));
  EXPECT_TRUE(closed_outward(make_cylinder(0.07f, 1.2f, 10)));
  Mesh two = make_box({1, 1, 1});
  append_mesh(two, make_box({0.5f, 3, 0.5f}), glm::translate(glm::mat4(1.0f), {0.3f, 0, 0}));
  compute_bounds(two);
  EXPECT_TRUE(closed_outward(two)) << "two overlapping solids are still a solid's boundary";
  Mesh far;
  append_mesh(far, make_box({1, 1, 1}), glm::translate(glm::mat4(1.0f), {1e6f, -3e6f, 2e6f}));
  EXPECT_TRUE(closed_outward(far)) << "far from its origin, welded in cells of its own size";
}

TEST(ClosedMesh, open_inside_out_hollow_and_broken_meshes_are_not_closed) {
  EXPECT_FALSE(closed_outward(quad()));
  Mesh holed = make_box({1, 1, 1});
  holed.indices.resize(holed.indices.size() - 3);
  EXPECT_FALSE(closed_outward(holed)) << "one triangle missing";
  EXPECT_FALSE(closed_outward(reversed(make_box({1, 1, 1})))) << "wound inward";
  Mesh hollow = make_box({2, 2, 2});
  append_mesh(hollow, reversed(make_box({1, 1, 1})), glm::mat4(1.0f));
  compute_bounds(hollow);
  EXPECT_FALSE(closed_outward(hollow)) << "a cavity's inward part: drawn by both faces";
  EXPECT_FALSE(closed_outward(Mesh{}));
  Mesh bad_index = make_box({1, 1, 1});
  bad_index.indices[4] = 1000;
  EXPECT_FALSE(closed_outward(bad_index));
  Mesh nan = make_box({1, 1, 1});
  nan.positions[0].x = NAN;
  compute_bounds(nan);
  EXPECT_FALSE(closed_outward(nan));
}

TEST(ClosedMesh, every_mesh_of_the_builtin_scenes_is_closed_and_the_flags_are_kept) {
  for (const Result<Scene>& s : {make_builtin_scene("default"), make_town_scene(1)}) {
    ASSERT_TRUE(s) << s.error().message;
    const auto flags = cached_closed_meshes(*s);
    ASSERT_EQ(flags->size(), s->meshes.size());
    for (size_t m = 0; m < flags->size(); ++m) EXPECT_TRUE((*flags)[m]) << s->meshes[m].name;
    EXPECT_EQ(cached_closed_meshes(*s), flags) << "computed once per geometry revision";
  }
}

// builtin:default with an open quad and a mirrored crate added as casters.
Scene scene_with_open_and_mirrored_casters() {
  Result<Scene> r = make_builtin_scene("default");
  EXPECT_TRUE(r);
  Scene s = std::move(*r);
  s.meshes.push_back(quad());
  s.objects.push_back({"Quad", int(s.meshes.size() - 1), 0,
                       glm::translate(glm::mat4(1.0f), {1.0f, 1.5f, 1.0f})});
  s.objects.push_back({"Mirrored", s.objects[5].mesh, 0,
                       glm::scale(glm::translate(glm::mat4(1.0f), {-1.0f, 0.5f, 1.0f}),
                                  {-1.0f, 1.0f, 1.0f})});
  s.geometry_revision = next_geometry_revision();
  return s;
}

std::set<int> as_set(const std::vector<int>& v) { return {v.begin(), v.end()}; }

TEST(ClosedMesh, cascades_put_unmirrored_solids_first_and_open_or_mirrored_casters_after) {
  const Scene s = scene_with_open_and_mirrored_casters();
  ASSERT_EQ(s.objects[5].name, "Crate");
  const Camera& camera = s.camera;
  PlanSettings settings;
  settings.target = PlanTarget::kModern;
  settings.shadows.alternate = false;
  const FramePlan plan = plan_frame(s, camera, settings);
  settings.shadows.solids_by_front_faces = false;
  const FramePlan both = plan_frame(s, camera, settings);
  settings.shadows.solids_by_front_faces = true;
  settings.shadows.pancake = Pancake::kVertex;
  const FramePlan vertex = plan_frame(s, camera, settings);
  const int quad = int(s.objects.size() - 2), mirrored = int(s.objects.size() - 1);
  ASSERT_FALSE(plan.shadows.cascades.empty());
  int found = 0;
  for (size_t c = 0; c < plan.shadows.cascades.size(); ++c) {
    const ShadowCascadePlan& k = plan.shadows.cascades[c];
    EXPECT_EQ(as_set(k.casters), as_set(both.shadows.cascades[c].casters)) << "the same casters";
    EXPECT_EQ(both.shadows.cascades[c].front_faces_only, 0);
    EXPECT_EQ(vertex.shadows.cascades[c].front_faces_only, 0) << "per-vertex clamp: both faces";
    ASSERT_LE(k.front_faces_only, int(k.casters.size()));
    for (int i = 0; i < int(k.casters.size()); ++i) {
      const int o = k.casters[size_t(i)];
      const bool open_or_mirrored = o == quad || o == mirrored;
      found += open_or_mirrored;
      EXPECT_EQ(i < k.front_faces_only, !open_or_mirrored) << s.objects[size_t(o)].name;
    }
  }
  EXPECT_GT(found, 0) << "the quad or the mirrored crate casts into some cascade";
}

}  // namespace
}  // namespace twinlight::core
