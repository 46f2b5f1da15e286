// builtin:default has what the techniques need: named parts, closed meshes, a Wii-level budget.
#include <cstdio>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/sh/rig.hpp"

namespace twinlight::core {
namespace {

// Every edge of a closed, consistently wound mesh appears once in each direction. Vertices are
// welded by position, since flat-shaded boxes split them per face.
size_t open_edges(const Mesh& m) {
  auto key = [&](uint32_t i) {
    const glm::vec3 p = glm::round(m.positions[i] * 1e4f);
    return std::make_tuple(int(p.x), int(p.y), int(p.z));
  };
  std::map<std::tuple<std::tuple<int, int, int>, std::tuple<int, int, int>>, int> edges;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const auto a = key(m.indices[t + e]), b = key(m.indices[t + (e + 1) % 3]);
      if (a == b) continue;  // degenerate edge at a pole
      edges[{a, b}] += 1;
    }
  }
  size_t open = 0;
  for (const auto& [e, n] : edges) {
    const auto rev = std::make_tuple(std::get<1>(e), std::get<0>(e));
    auto it = edges.find(rev);
    if (it == edges.end() || it->second != n) ++open;
  }
  return open;
}

TEST(BuiltinScene, default_has_the_parts_the_techniques_name) {
  const Scene s = make_builtin_scene("default").value();
  for (const char* name :
       {"Floor", "Wall_North", "Wall_West", "Stairs", "Columns", "Crate", "Ball", "Hero", "Room"}) {
    EXPECT_GE(s.find_object(name), 0) << name;
  }
  std::printf("builtin:default: %zu objects, %zu triangles\n", s.objects.size(),
              s.triangle_count());
  EXPECT_LT(s.triangle_count(), 15000u);  // a Wii-level triangle budget
}

TEST(BuiltinScene, every_mesh_is_closed_and_consistently_wound) {
  const Scene s = make_builtin_scene("default").value();
  for (const Mesh& m : s.meshes) EXPECT_EQ(open_edges(m), 0u) << m.name;
}

TEST(BuiltinScene, hero_stands_on_the_floor) {
  const Scene s = make_builtin_scene("default").value();
  const Object& hero = s.objects[s.find_object("Hero")];
  const float feet = glm::vec3(hero.world * glm::vec4(s.meshes[hero.mesh].bounds.min, 1.0f)).y;
  EXPECT_NEAR(feet, 0.0f, 1e-5f);
}

TEST(BuiltinScene, light_rig_has_a_negative_down_light) {
  const Scene s = make_builtin_scene("default").value();
  EXPECT_LT(s.light_rig.axes[RigDesc::kNegY].r, 0.0f);
  EXPECT_LT(rig_exact_ambient(s.light_rig, {0, -1, 0}).r,
            rig_exact_ambient(s.light_rig, {0, 1, 0}).r);
}

TEST(BuiltinScene, unknown_builtin_is_an_error_listing_the_known) {
  const auto r = make_builtin_scene("nope");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("builtin:nope"), std::string::npos);
  EXPECT_NE(r.error().message.find("default"), std::string::npos);
}

}  // namespace
}  // namespace twinlight::core
