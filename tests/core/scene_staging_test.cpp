// The scene file's `transform` and `floor` (core/scene_io/scene_staging.hpp): a model made elsewhere is
// placed and stood on a closed floor by its scene file, and bad values name their key path.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/scene_io/scene_file.hpp"
#include "core/scene_io/scene_loader.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

const std::string kBox = TWINLIGHT_ASSETS "/models/Box/Box.gltf";  // unit cube centred at z = 2

core::Result<core::Scene> parse(const std::string& body) {
  return core::parse_scene_json("{\"gltf\": \"" + kBox + "\", " + body + "}", "t.scene.json", "");
}

TEST(SceneStaging, transform_scales_rotates_then_translates_every_object) {
  auto s =
      parse(R"("transform": {"scale": 2, "rotation_deg": [0, 90, 0], "translate": [1, 2, 3]})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const core::Bounds b = core::scene_bounds(*s);
  // Centre (0,0,2) -> scale (0,0,4) -> 90 deg about Y (4,0,0) -> translate (5,2,3); side 2.
  std::printf("bounds min %.4f %.4f %.4f max %.4f %.4f %.4f\n", b.min.x, b.min.y, b.min.z, b.max.x,
              b.max.y, b.max.z);
  EXPECT_NEAR(b.center().x, 5.0f, 1e-4f);
  EXPECT_NEAR(b.center().y, 2.0f, 1e-4f);
  EXPECT_NEAR(b.center().z, 3.0f, 1e-4f);
  EXPECT_NEAR(b.max.x - b.min.x, 2.0f, 1e-4f);
  // No camera in the file: the loader's framing follows the model to where it now is.
  EXPECT_NEAR(glm::length(s->camera.target - b.center()), 0.0f, 1e-3f);
}

TEST(SceneStaging, floor_is_a_closed_slab_whose_top_is_at_y) {
  auto s = parse(R"("floor": {"y": -0.5, "center": [0, 2], "size": 6, "thickness": 0.25,
                              "color": [0.2, 0.3, 0.4]})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const int floor = s->find_object("Floor");
  ASSERT_GE(floor, 0);
  const core::Object& o = s->objects[floor];
  const core::Mesh& m = s->meshes[o.mesh];
  const glm::vec3 top = glm::vec3(o.world * glm::vec4(m.bounds.max, 1.0f));
  const glm::vec3 bottom = glm::vec3(o.world * glm::vec4(m.bounds.min, 1.0f));
  EXPECT_NEAR(top.y, -0.5f, 1e-6f);
  EXPECT_NEAR(bottom.y, -0.75f, 1e-6f);
  EXPECT_NEAR(top.x - bottom.x, 6.0f, 1e-5f);
  EXPECT_NEAR(0.5f * (top.z + bottom.z), 2.0f, 1e-5f);
  EXPECT_EQ(m.indices.size(), 36u);  // six faces: closed, so ray parity sees solid ground
  EXPECT_FLOAT_EQ(s->materials[o.material].base_color.g, 0.3f);
}

TEST(SceneStaging, bad_values_name_the_key_path) {
  const std::pair<const char*, const char*> cases[] = {
      {R"("transform": {"scale": 0})", "transform.scale"},
      {R"("transform": {"scale": -1})", "transform.scale"},
      {R"("transform": {"skew": 1})", "transform.skew"},
      {R"("transform": {"translate": [1, 2]})", "transform.translate"},
      {R"("floor": {"size": -2})", "floor.size"},
      {R"("floor": {"center": [0, 1, 2]})", "floor.center"},
      {R"("floor": {"y": "low"})", "floor.y"},
      {R"("floor": {"color": [1, -1, 0]})", "floor.color[1]"},
      {R"("floor": {"thickness": 0})", "floor.thickness"},
  };
  for (const auto& [body, key] : cases) {
    auto s = parse(body);
    ASSERT_FALSE(s.ok()) << body;
    std::printf("  %s -> %s\n", body, s.error().message.c_str());
    EXPECT_NE(s.error().message.find(key), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find("t.scene.json"), std::string::npos);
  }
}

}  // namespace
