// Backends keep a scene's uploaded meshes while its geometry_revision stays the same, so two
// scenes must never share one: a backend given a metre box and then a millimetre box drew the
// metre meshes for both (tests/consistency/model_scale_test.cpp renders scenes in turn).
#include <gtest/gtest.h>


#include "core/scene_io/scene_loader.hpp"

using namespace twinlight;

TEST(SceneRevision, every_scene_starts_at_its_own_and_a_bump_cannot_reach_another) {
  const core::Scene a = core::load_scene("builtin:default").value();
  const core::Scene b = core::load_scene("builtin:default").value();
  core::Scene c;
  EXPECT_NE(a.geometry_revision, b.geometry_revision);
  EXPECT_NE(b.geometry_revision, c.geometry_revision);
  core::Scene copy = a;
  EXPECT_EQ(copy.geometry_revision, a.geometry_revision) << "a copy holds the same meshes";
  for (int i = 0; i < 1000; ++i) ++copy.geometry_revision;
  EXPECT_NE(copy.geometry_revision >> 32, b.geometry_revision >> 32);
  EXPECT_NE(copy.geometry_revision >> 32, c.geometry_revision >> 32);
}
