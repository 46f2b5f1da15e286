// SceneRaycaster::inside, which ao_truth counts, against closed-form insideness where faces
// coincide: two boxes stacked in one mesh (the top of one is the bottom of the other, as a wall's
// top is the bottom of its roof) and a box standing on another object (a wall on the floor). A
// walk that stepped past each nearest hit counted one of two coincident crossings and read a
// prism of points behind them the wrong way; every point must read as the boxes say.
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "core/reference/ao_truth.hpp"
#include "core/scene_io/scene_loader.hpp"

namespace twinlight::core {
namespace {

glm::mat4 at(const glm::vec3& p) { return glm::translate(glm::mat4(1.0f), p); }

// Box A: x, z in [-0.5, 0.5], y in [0, 1]; box B on top of it, y in [1, 2].
bool in_boxes(const glm::vec3& p) {
  return std::abs(p.x) < 0.5f && std::abs(p.z) < 0.5f && p.y > 0.0f && p.y < 2.0f;
}

Scene stacked(bool one_mesh) {
  Scene s;
  s.source = "test:stacked_boxes";
  s.materials.push_back({"grey", glm::vec3(0.5f)});
  if (one_mesh) {
    Mesh m;
    append_mesh(m, make_box({1.0f, 1.0f, 1.0f}), at({0, 0.5f, 0}));
    append_mesh(m, make_box({1.0f, 1.0f, 1.0f}), at({0, 1.5f, 0}));
    s.meshes.push_back(m);
    s.objects.push_back({"Stack", 0, 0, glm::mat4(1.0f)});
  } else {
    s.meshes.push_back(make_box({1.0f, 1.0f, 1.0f}));
    s.objects.push_back({"Lower", 0, 0, at({0, 0.5f, 0})});
    s.objects.push_back({"Upper", 0, 0, at({0, 1.5f, 0})});
  }
  return s;
}

void expect_every_point_as_the_boxes_say(bool one_mesh) {
  const Scene s = stacked(one_mesh);
  const SceneRaycaster caster(s);
  // Points whose ray passes through the shared face y = 1, from inside the lower box and
  // from the space below and beside it, plus points spread over the whole neighbourhood.
  const glm::vec3 dir = glm::normalize(glm::vec3(0.5773f, 0.6123f, 0.5404f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int wrong = 0, total = 0, through_shared_face = 0;
  for (int i = 0; i < 20000; ++i) {
    glm::vec3 p;
    if (i % 2 == 0) {
      const glm::vec3 on_face(0.45f * u(rng), 1.0f, 0.45f * u(rng));
      p = on_face - dir * (0.05f + 1.2f * (0.5f + 0.5f * u(rng)));
      ++through_shared_face;
    } else {
      p = glm::vec3(1.5f * u(rng), 1.0f + 1.5f * u(rng), 1.5f * u(rng));
    }
    // Points within 1 mm of a face are left out: float rounding may put them on either side.
    const glm::vec3 a = glm::abs(p);
    if (std::abs(a.x - 0.5f) < 1e-3f || std::abs(a.z - 0.5f) < 1e-3f ||
        std::abs(p.y) < 1e-3f || std::abs(p.y - 1.0f) < 1e-3f || std::abs(p.y - 2.0f) < 1e-3f)
      continue;
    ++total;
    wrong += caster.inside(p) != in_boxes(p);
  }
  std::printf("%s: %d of %d points read wrong (%d aimed through the shared face)\n",
              one_mesh ? "one mesh" : "two objects", wrong, total, through_shared_face);
  EXPECT_GT(total, 19000);
  EXPECT_EQ(wrong, 0);
}

TEST(SceneRaycaster, inside_counts_both_crossings_where_two_boxes_of_one_mesh_share_a_face) {
  expect_every_point_as_the_boxes_say(true);
}

TEST(SceneRaycaster, inside_counts_both_crossings_where_a_box_stands_on_another_object) {
  expect_every_point_as_the_boxes_say(false);
}

// The share of points near the scene's surfaces (a random vertex, moved up to 0.5 m each way)
// whose insideness differs between three ray directions (SceneRaycaster::inside_along).
double direction_disagreement(const Scene& s, int points) {
  const SceneRaycaster caster(s);
  const glm::vec3 dirs[3] = {glm::normalize(glm::vec3(0.5773f, 0.6123f, 0.5404f)),
                             glm::normalize(glm::vec3(-0.6412f, 0.4871f, -0.5933f)),
                             glm::normalize(glm::vec3(0.3217f, -0.7841f, 0.5303f))};
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  int differ = 0;
  for (int i = 0; i < points; ++i) {
    const Object& o = s.objects[rng() % s.objects.size()];
    const Mesh& m = s.meshes[o.mesh];
    const glm::vec3 v = glm::vec3(o.world * glm::vec4(m.positions[rng() % m.positions.size()], 1));
    const glm::vec3 p = v + glm::vec3(u(rng), u(rng), u(rng));
    const bool a = caster.inside_along(p, dirs[0]);
    differ += a != caster.inside_along(p, dirs[1]) || a != caster.inside_along(p, dirs[2]);
  }
  return double(differ) / points;
}

// builtin:default is closed meshes only, some of them boxes merged with shared and overlapping
// faces: ao_truth's insideness is the same along every direction, so it is a ground truth there.
TEST(SceneRaycaster, every_ray_direction_agrees_on_builtin_default) {
  Result<Scene> s = load_scene("builtin:default");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_TRUE(SceneRaycaster(*s).closed());
  const double d = direction_disagreement(*s, 20000);
  std::printf("builtin:default: ray directions disagree at %.3f %% of points\n", 100 * d);
  EXPECT_LE(d, 1e-3);  // points within float rounding of a face
}

// JapaneseTemple is one open mesh (17,873 boundary edges, 5,031 edges shared by more than two
// triangles): inside and outside are not defined, and one ray's answer changes with its direction.
// Its ao_truth is the answer of one direction, not a ground truth (docs/ssao.md).
TEST(SceneRaycaster, the_open_japanese_temple_reads_differently_along_each_direction) {
  Result<Scene> s = load_scene(std::string(TWINLIGHT_TEST_SCENES) +
                               "/assets/japanese_temple.scene.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_FALSE(SceneRaycaster(*s).closed());
  const double d = direction_disagreement(*s, 20000);
  std::printf("JapaneseTemple: ray directions disagree at %.2f %% of points\n", 100 * d);
  EXPECT_GE(d, 0.01);
}

}  // namespace
}  // namespace twinlight::core
