// Main-camera culling in plan_frame: a draw outside the view frustum, or whose bounding
// sphere spans under PlanSettings::main_contribution_px (1 px), leaves the main view and keeps
// casting; the plan for one backend leaves out what only the other reads.
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/mesh_builder.hpp"

namespace twinlight::core {
namespace {

// A camera at the origin looking down -Z (60 degrees, 480 px high: 415.7 px per unit of tan) and
// unit boxes (bounding-sphere diameter sqrt(3)) placed and scaled at will.
Scene boxes(const std::vector<std::pair<glm::vec3, float>>& placed) {
  Scene s = make_builtin_scene("default").value();
  s.meshes = {make_box(glm::vec3(1.0f))};
  s.objects.clear();
  s.volumes.clear();
  s.drop_shadow.reset();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  for (size_t i = 0; i < placed.size(); ++i) {
    const glm::mat4 m =
        glm::scale(glm::translate(glm::mat4(1.0f), placed[i].first), glm::vec3(placed[i].second));
    s.objects.push_back({"box" + std::to_string(i), 0, 0, m});
  }
  s.camera.position = glm::vec3(0.0f);
  s.camera.target = {0.0f, 0.0f, -1.0f};
  s.camera.fov_y_deg = 60.0f;
  s.camera.near = 0.1f;
  s.camera.far = 1000.0f;
  ++s.geometry_revision;
  return s;
}

TEST(MainCulling, frustum_and_one_pixel_contribution_leave_the_main_view_only) {
  // Diameter in px of a box of scale k at distance d: 415.7 * sqrt(3) k / d.
  const Scene s = boxes({{{0, 0, -10}, 1.0f},     // 72 px: drawn
                         {{0, 0, 10}, 1.0f},      // behind the camera: frustum
                         {{50, 0, -10}, 1.0f},    // far to the right: frustum
                         {{0, 0, -500}, 0.5f},    // 0.72 px: contribution
                         {{0, 0, -500}, 0.8f}});  // 1.15 px: drawn
  PlanSettings ps;
  const FramePlan p = plan_frame(s, s.camera, ps);
  const bool expect[5] = {true, false, false, false, true};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(p.draws[i].main_visible, expect[i]) << "box" << i;
  std::printf("main culling: %d drawn, %d by frustum, %d by contribution\n", p.main_culling.drawn,
              p.main_culling.removed_frustum, p.main_culling.removed_contribution);
  EXPECT_EQ(p.main_culling.drawn, 2);
  EXPECT_EQ(p.main_culling.removed_frustum, 2);
  EXPECT_EQ(p.main_culling.removed_contribution, 1);
  // Culled from the main view, still a draw (shadow casters are chosen per cascade).
  EXPECT_EQ(p.draws.size(), 5u);
  // At 2 px the 1.15 px box goes too; at 0 px the 0.72 px one comes back.
  ps.main_contribution_px = 2.0f;
  EXPECT_FALSE(plan_frame(s, s.camera, ps).draws[4].main_visible);
  ps.main_contribution_px = 0.0f;
  EXPECT_TRUE(plan_frame(s, s.camera, ps).draws[3].main_visible);
}

TEST(MainCulling, query_box_holds_the_object_and_is_skipped_when_the_camera_is_inside) {
  const Scene s = boxes({{{0, 0, -10}, 1.0f}, {{0, 0, 0}, 4.0f}});
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  EXPECT_TRUE(p.draws[0].query);
  EXPECT_FALSE(p.draws[1].query);  // the camera is inside: drawn without asking
  // Every corner of the object lies inside the query box (in its unit-cube space).
  const glm::mat4 to_box = glm::inverse(p.draws[0].query_box_view) * p.view;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner(c & 1 ? 0.5f : -0.5f, c & 2 ? 0.5f : -0.5f, c & 4 ? -9.5f : -10.5f);
    const glm::vec3 u = glm::vec3(to_box * glm::vec4(corner, 1.0f));
    EXPECT_LT(glm::max(glm::max(std::abs(u.x), std::abs(u.y)), std::abs(u.z)), 0.99f);
  }
}

TEST(MainCulling, an_occluder_is_a_draw_with_few_triangles_for_its_box_area) {
  // A unit box has 12 triangles over 6 m^2 (2 a m^2): not an occluder. Scaled 2x, 24 m^2: one.
  // A sphere of 168 triangles needs 168 m^2 of box: radius 4 (a box of 384 m^2) is one.
  Scene s = boxes({{{0, 0, -10}, 1.0f}, {{0, 0, -10}, 2.0f}});
  s.meshes.push_back(make_uv_sphere(1.0f, 12, 8));
  ASSERT_EQ(s.meshes[1].indices.size() / 3, 168u);
  auto at = [](float x, float k) {
    return glm::scale(glm::translate(glm::mat4(1.0f), {x, 0, -30}), glm::vec3(k));
  };
  s.objects.push_back({"ball", 1, 0, at(-8.0f, 2.0f)});   // a box of 96 m^2
  s.objects.push_back({"globe", 1, 0, at(8.0f, 4.0f)});  // 384 m^2
  ++s.geometry_revision;
  const FramePlan p = plan_frame(s, s.camera, PlanSettings{});
  const bool expect[4] = {false, true, false, true};
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(p.draws[i].main_visible) << i;
    EXPECT_EQ(p.draws[i].occluder, expect[i]) << s.objects[i].name;
  }
  EXPECT_EQ(p.main_culling.occluders, 2);
}

TEST(MainCulling, auto_occlusion_culls_only_a_main_view_of_many_draws) {
  // Under kAutoOcclusionDraws main draws, none (the pyramid's fixed cost buys nothing); at or
  // over, Hi-Z, or the queries where the plan submits per draw. Asked for, Hi-Z stays.
  std::vector<std::pair<glm::vec3, float>> many(static_cast<size_t>(kAutoOcclusionDraws));
  for (size_t i = 0; i < many.size(); ++i)
    many[i] = {{float(i % 40) - 20.0f, float(i / 40) - 12.0f, -60.0f}, 0.5f};
  const std::vector<std::pair<glm::vec3, float>> few(many.begin(), many.begin() + 9);
  const Scene a = boxes(few), b = boxes(many);
  PlanSettings ps;
  ASSERT_EQ(ps.occlusion, Occlusion::kAuto);
  EXPECT_EQ(plan_frame(a, a.camera, ps).occlusion, Occlusion::kOff);
  const FramePlan p = plan_frame(b, b.camera, ps);
  ASSERT_EQ(p.main_culling.drawn, kAutoOcclusionDraws);
  EXPECT_EQ(p.occlusion, Occlusion::kHiZ);
  ps.submission = Submission::kPerDraw;
  EXPECT_EQ(plan_frame(b, b.camera, ps).occlusion, Occlusion::kQueries);
  ps.submission = Submission::kMultiDraw;
  ps.occlusion = Occlusion::kHiZ;
  EXPECT_EQ(plan_frame(a, a.camera, ps).occlusion, Occlusion::kHiZ);
}

TEST(PlanTarget, a_plan_for_one_backend_leaves_out_what_only_the_other_reads) {
  const Scene s = make_builtin_scene("default").value();
  PlanSettings ps;
  const FramePlan both = plan_frame(s, s.camera, ps);
  ps.target = PlanTarget::kModern;
  const FramePlan modern = plan_frame(s, s.camera, ps);
  ps.target = PlanTarget::kLegacy;
  const FramePlan legacy = plan_frame(s, s.camera, ps);
  EXPECT_GT(both.ambient_lut_color.rgba.size(), 0u);
  EXPECT_TRUE(both.shadows.enabled && both.legacy_shadow.enabled);
  EXPECT_EQ(modern.ambient_lut_color.rgba.size(), 0u);
  EXPECT_FALSE(modern.legacy_shadow.enabled);
  EXPECT_TRUE(modern.shadows.enabled);
  EXPECT_EQ(legacy.ambient_lut_color.rgba, both.ambient_lut_color.rgba);
  EXPECT_TRUE(legacy.legacy_shadow.enabled);
  EXPECT_FALSE(legacy.shadows.enabled);
  EXPECT_EQ(modern.target, PlanTarget::kModern);
}

}  // namespace
}  // namespace twinlight::core
