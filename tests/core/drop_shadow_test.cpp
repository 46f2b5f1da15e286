// The drop shadow's box (core/shadows/drop_shadow.hpp): found straight down under the node, its
// projection straight down, its thickness the box's height; read from the scene file.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/scene_io/builtin_scene.hpp"
#include "core/shadows/drop_shadow.hpp"
#include "core/plan/frame_plan.hpp"
#include "core/base/mesh_builder.hpp"
#include "core/scene_io/scene_file.hpp"

namespace twinlight::core {
namespace {

glm::vec3 to_box(const DropShadowBox& b, const glm::vec3& p) {
  const glm::vec4 c = b.world_to_box * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

TEST(DropShadow, builtin_default_box_stands_on_the_floor_under_hero) {
  const Scene s = make_builtin_scene("default").value();
  ASSERT_TRUE(s.drop_shadow.has_value());
  const auto box = build_drop_shadow_box(s, *s.drop_shadow);
  ASSERT_TRUE(box.has_value());
  const glm::vec3 hero = glm::vec3(s.objects[s.find_object("Hero")].world[3]);
  std::printf(
      "ground (%.3f %.3f %.3f) normal (%.3f %.3f %.3f), hero at (%.3f %.3f), box y "
      "[%.3f, %.3f]\n",
      box->ground.point.x, box->ground.point.y, box->ground.point.z, box->ground.normal.x,
      box->ground.normal.y, box->ground.normal.z, hero.x, hero.z, box->bottom_y, box->top_y);
  EXPECT_EQ(box->ground.object, s.find_object("Floor"));
  EXPECT_NEAR(box->ground.point.y, 0.0f, 1e-5f);
  EXPECT_NEAR(box->ground.normal.y, 1.0f, 1e-5f);
  EXPECT_LT(glm::length(glm::vec2(box->ground.point.x - hero.x, box->ground.point.z - hero.z)),
            0.1f);
  EXPECT_NEAR(box->top_y - box->ground.point.y, 2.0f, 1e-5f);
  // Straight down: a vertical line through the ground point stays at the box's centre.
  for (float y : {0.0f, 0.7f, 1.9f}) {
    const glm::vec3 c = to_box(*box, box->ground.point + glm::vec3(0, y, 0));
    EXPECT_NEAR(c.x, 0.0f, 1e-5f);
    EXPECT_NEAR(c.y, 0.0f, 1e-5f);
    EXPECT_GT(c.z, -1.0f);
    EXPECT_LT(c.z, 1.0f);
  }
  // Footprint: width / 2 to the side is the box's edge; below the thickness is outside.
  EXPECT_NEAR(to_box(*box, box->ground.point + glm::vec3(0.4f, 0, 0)).x, 1.0f, 1e-5f);
  EXPECT_NEAR(std::abs(to_box(*box, box->ground.point + glm::vec3(0, 0, 0.4f)).y), 1.0f, 1e-5f);
  EXPECT_GT(to_box(*box, box->ground.point - glm::vec3(0, 0.2f, 0)).z, 1.0f);
  EXPECT_LT(to_box(*box, box->ground.point + glm::vec3(0, 2.2f, 0)).z, -1.0f);
}

TEST(DropShadow, ground_is_the_highest_surface_below_even_on_a_slope) {
  Scene s;
  s.materials.push_back({"m", glm::vec3(0.5f)});
  s.meshes.push_back(make_box({10.0f, 1.0f, 10.0f}));
  s.objects.push_back({"Floor", 0, 0, glm::translate(glm::mat4(1.0f), {0, -0.5f, 0})});
  // A ramp tilted 20 degrees about Z, its top surface through (0, 1, 0).
  s.meshes.push_back(make_box({3.0f, 0.2f, 3.0f}));
  const float tilt = glm::radians(20.0f);
  s.objects.push_back({"Ramp", 1, 0,
                       glm::rotate(glm::translate(glm::mat4(1.0f), {0, 1.0f, 0}), tilt, {0, 0, 1}) *
                           glm::translate(glm::mat4(1.0f), {0, -0.1f, 0})});
  s.meshes.push_back(make_box({0.3f, 1.0f, 0.3f}));
  s.objects.push_back({"Hero", 2, 0, glm::translate(glm::mat4(1.0f), {0, 1.55f, 0})});
  const auto box = build_drop_shadow_box(s, DropShadowDesc{"Hero", 0.8f, 2.0f});
  ASSERT_TRUE(box.has_value());
  const float slack = box->ground.point.y - box->bottom_y;
  std::printf("slope ground y %.4f normal (%.4f %.4f %.4f) slack below %.4f m\n",
              box->ground.point.y, box->ground.normal.x, box->ground.normal.y, box->ground.normal.z,
              slack);
  EXPECT_EQ(box->ground.object, 1);
  EXPECT_NEAR(box->ground.point.y, 1.0f, 1e-4f);
  EXPECT_NEAR(box->ground.normal.y, std::cos(tilt), 1e-4f);
  // The footprint's lowest corner lies 0.4 sqrt(2) tan(20 deg) below the centre: covered.
  EXPECT_GE(slack, 0.4f * std::sqrt(2.0f) * std::tan(tilt));
  EXPECT_LT(slack, 0.4f * std::sqrt(2.0f) * std::tan(tilt) + 0.1f);
}

TEST(DropShadow, scene_file_drop_shadow_is_read_into_the_scene_and_planned) {
  auto r = parse_scene_json(
      R"({"gltf": "builtin:default", "drop_shadow": {"node": "Ball", "width": 0.5, "height": 1.5}})",
      "test.scene.json", ".");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->drop_shadow.has_value());
  EXPECT_EQ(r->drop_shadow->node, "Ball");
  EXPECT_FLOAT_EQ(r->drop_shadow->width, 0.5f);
  EXPECT_FLOAT_EQ(r->drop_shadow->height, 1.5f);
  const FramePlan plan = plan_frame(*r, r->camera, PlanSettings{});
  ASSERT_TRUE(plan.drop_shadow.enabled);
  EXPECT_EQ(plan.drop_shadow.caster_mesh, r->objects[r->find_object("Ball")].mesh);
  // The eye-space texgen planes take the ground point to the map's centre.
  const glm::vec4 g = plan.view * glm::vec4(plan.drop_shadow.box.ground.point, 1.0f);
  const auto& t = plan.drop_shadow.texgen_planes;
  std::printf("ground in map coords: %.4f %.4f %.4f\n", glm::dot(t[0], g), glm::dot(t[1], g),
              glm::dot(t[2], g));
  EXPECT_NEAR(glm::dot(t[0], g), 0.5f, 1e-4f);
  EXPECT_NEAR(glm::dot(t[1], g), 0.5f, 1e-4f);
  EXPECT_GT(glm::dot(plan.drop_shadow.clip_bottom_view, g), 0.0f);
  EXPECT_GT(glm::dot(plan.drop_shadow.clip_top_view, g), 0.0f);
  PlanSettings off;
  off.drop_shadow = false;
  EXPECT_FALSE(plan_frame(*r, r->camera, off).drop_shadow.enabled);
}

TEST(DropShadow, screen_rect_holds_the_box_and_is_the_whole_frame_from_inside_it) {
  const Scene scene = make_builtin_scene("default").value();
  PlanSettings ps;
  ps.width = 640;
  ps.height = 480;
  const FramePlan plan = plan_frame(scene, scene.camera, ps);
  ASSERT_TRUE(plan.drop_shadow.enabled);
  const glm::ivec4 r = plan.drop_shadow.screen_rect;
  std::printf("rect [%d, %d] to [%d, %d]\n", r.x, r.y, r.z, r.w);
  EXPECT_GE(r.x, 0);
  EXPECT_GE(r.y, 0);
  EXPECT_LE(r.z, 640);
  EXPECT_LE(r.w, 480);
  // Every corner of the box (and its ground point) projects inside.
  for (int c = 0; c < 9; ++c) {
    const glm::vec4 local = c < 8 ? glm::vec4((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1, 1)
                                  : glm::vec4(glm::vec3(plan.drop_shadow.view_to_box *
                                                        plan.view *
                                                        glm::vec4(plan.drop_shadow.box.ground.point, 1)),
                                              1);
    const glm::vec4 clip = plan.projection * (plan.drop_shadow.box_model_view * local);
    const glm::vec2 px = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(640, 480);
    EXPECT_GE(px.x, float(r.x)) << c;
    EXPECT_LE(px.x, float(r.z)) << c;
    EXPECT_GE(px.y, float(r.y)) << c;
    EXPECT_LE(px.y, float(r.w)) << c;
  }
  EXPECT_LT((r.z - r.x) * (r.w - r.y), 640 * 480 / 10);
  // A camera standing in the box sees it around and behind itself: the whole frame.
  Camera inside = scene.camera;
  inside.position = plan.drop_shadow.box.ground.point + glm::vec3(0.0f, 0.3f, 0.0f);
  inside.target = inside.position + glm::vec3(0.0f, 0.0f, -1.0f);
  const FramePlan near = plan_frame(scene, inside, ps);
  ASSERT_TRUE(near.drop_shadow.enabled);
  EXPECT_EQ(near.drop_shadow.screen_rect, glm::ivec4(0, 0, 640, 480));
}

}  // namespace
}  // namespace twinlight::core
