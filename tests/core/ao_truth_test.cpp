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
  // Points whose parity ray passes through the shared face y = 1, from inside the lower box and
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

}  // namespace
}  // namespace twinlight::core
