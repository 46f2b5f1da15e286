// Occlusion queries: issued after the depth pre-pass, read before the main pass. A box
// hidden behind a wall is not drawn in the main pass, and the frame is the same, byte for byte,
// as the one drawn without queries; on builtin:default too.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/mesh_builder.hpp"
#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

using namespace testing_gl;
constexpr int kW = 320, kH = 240;

core::Scene wall_scene() {
  core::Scene s = default_scene();
  s.meshes = {core::make_box({20.0f, 0.2f, 20.0f}), core::make_box({6.0f, 3.0f, 0.3f}),
              core::make_box(glm::vec3(1.0f))};
  s.objects.clear();
  s.volumes.clear();
  s.drop_shadow.reset();
  s.materials = {{"grey", glm::vec3(0.6f)}};
  auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
  s.objects.push_back({"floor", 0, 0, at({0, -0.1f, 0})});
  s.objects.push_back({"wall", 1, 0, at({0, 1.5f, 0})});
  s.objects.push_back({"hidden", 2, 0, at({0, 0.5f, -2.0f})});
  s.objects.push_back({"seen", 2, 0, at({2.0f, 0.5f, 2.5f})});
  s.camera.position = {0.0f, 1.4f, 7.0f};
  s.camera.target = {0.0f, 1.0f, 0.0f};
  s.camera.fov_y_deg = 50.0f;
  s.camera.near = 0.1f;
  s.camera.far = 60.0f;
  ++s.geometry_revision;
  return s;
}

struct Pair {
  core::Frame with, without;
};

Pair render_both(const core::Scene& s) {
  core::PlanSettings ps;
  ps.width = kW;
  ps.height = kH;
  platform::Session session = open_or_fail("modern", "egl", kW, kH);
  const std::vector<std::string> aovs = {"ambient", "direct", "depth", "normal", "shadow"};
  Pair r;
  r.with = render_or_fail(session, core::plan_frame(s, s.camera, ps), aovs);
  ps.occlusion_queries = false;
  r.without = render_or_fail(session, core::plan_frame(s, s.camera, ps), aovs);
  return r;
}

void expect_same(const Pair& p) {
  EXPECT_EQ(p.with.color, p.without.color);
  for (const auto& [name, aov] : p.without.aovs) {
    ASSERT_EQ(p.with.aovs.count(name), 1u) << core::aov_name(name);
    EXPECT_EQ(p.with.aovs.at(name).data, aov.data) << core::aov_name(name);
  }
}

TEST(OcclusionQueries, a_box_behind_a_wall_is_not_drawn_and_the_frame_is_unchanged) {
  const Pair p = render_both(wall_scene());
  ASSERT_EQ(p.with.counters.count("occluded"), 1u);
  std::printf("wall scene: %.0f queries, %.0f occluded; without queries: %zu counters\n",
              p.with.counters.at("occlusion_queries"), p.with.counters.at("occluded"),
              p.without.counters.size());
  EXPECT_EQ(p.with.counters.at("occlusion_queries"), 4.0);
  EXPECT_EQ(p.with.counters.at("occluded"), 1.0);  // "hidden", and nothing else
  EXPECT_EQ(p.without.counters.count("occluded"), 0u);
  expect_same(p);
}

TEST(OcclusionQueries, builtin_default_renders_the_same_with_and_without_queries) {
  const Pair p = render_both(default_scene());
  std::printf("builtin:default: %.0f queries, %.0f occluded\n",
              p.with.counters.at("occlusion_queries"), p.with.counters.at("occluded"));
  EXPECT_GT(p.with.counters.at("occlusion_queries"), 5.0);
  expect_same(p);
}

}  // namespace
