// Tests of builtin:town (core/scene_io/builtin_town.cpp): the object count the culling work needs, a load
// time and memory that stay bounded at 100k objects, determinism for a seed, and the query.
#include <chrono>

#include <gtest/gtest.h>

#include "core/scene_io/builtin_scene.hpp"
#include "core/scene_io/scene_loader.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

size_t vertex_count(const core::Scene& s) {
  size_t n = 0;
  for (const core::Mesh& m : s.meshes) n += m.positions.size();
  return n;
}

TEST(BuiltinTown, four_thousand_blocks_reach_100k_objects_in_bounded_time_sharing_few_meshes) {
  const auto t0 = std::chrono::steady_clock::now();
  core::Result<core::Scene> r = core::load_scene("builtin:town?blocks=4000");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.ok()) << r.error().message;
  const core::Scene& s = *r;
  EXPECT_GE(s.objects.size(), 100000u);
  EXPECT_LE(s.meshes.size(), 8u) << "objects share a few meshes";
  EXPECT_LT(vertex_count(s), 10000u);
  for (const core::Object& o : s.objects) {
    ASSERT_LT(static_cast<size_t>(o.mesh), s.meshes.size());
    ASSERT_LT(static_cast<size_t>(o.material), s.materials.size());
  }
  const core::Bounds b = core::scene_bounds(s);
  std::printf(
      "  blocks=4000: %zu objects, %zu meshes (%zu vertices), %zu materials, %zu triangles"
      " drawn, bounds (%g %g %g)..(%g %g %g), made in %.0f ms\n",
      s.objects.size(), s.meshes.size(), vertex_count(s), s.materials.size(), s.triangle_count(),
      b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, ms);
  EXPECT_LT(ms, 5000.0);
  EXPECT_GT(s.camera.far, s.camera.near);
  EXPECT_GT(b.max.x - b.min.x, 2000.0f) << "64 blocks of 40 m a side";
}

TEST(BuiltinTown, a_seed_gives_the_same_town_and_another_seed_another) {
  core::Scene a = core::make_builtin_scene("town?blocks=50&seed=7").value();
  core::Scene b = core::make_builtin_scene("town?seed=7&blocks=50").value();
  core::Scene c = core::make_builtin_scene("town?blocks=50&seed=8").value();
  ASSERT_EQ(a.objects.size(), b.objects.size());
  size_t same_as_c = 0;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    ASSERT_EQ(a.objects[i].name, b.objects[i].name);
    ASSERT_EQ(a.objects[i].world, b.objects[i].world);
    ASSERT_EQ(a.objects[i].material, b.objects[i].material);
    if (i < c.objects.size()) same_as_c += a.objects[i].world == c.objects[i].world;
  }
  for (size_t i = 0; i < a.materials.size(); ++i) {
    ASSERT_EQ(a.materials[i].base_color, b.materials[i].base_color);
  }
  std::printf("  seed 7: %zu objects; seed 8: %zu objects, %zu placed identically\n",
              a.objects.size(), c.objects.size(), same_as_c);
  EXPECT_LT(same_as_c, a.objects.size() / 10);
}

TEST(BuiltinTown, default_is_16_blocks_and_bad_queries_are_errors) {
  core::Scene s = core::make_builtin_scene("town").value();
  EXPECT_GE(s.objects.size(), 16u * 27u);
  EXPECT_LT(s.objects.size(), 17u * 27u + 16u * 8u);
  EXPECT_EQ(s.source, "builtin:town?blocks=16&seed=1");
  for (const char* bad :
       {"town?blocks=0", "town?blocks=100001", "town?blocks=-3", "town?blocks=", "town?blocks=12x",
        "town?size=3", "town?", "town?blocks=99999999999999999999",
        "town?seed=99999999999999999999", "towns"}) {
    core::Result<core::Scene> r = core::make_builtin_scene(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().message.rfind(std::string("builtin:") + bad + ": ", 0), 0u)
        << r.error().message;
    std::printf("  %s\n", r.error().message.c_str());
  }
}

}  // namespace
